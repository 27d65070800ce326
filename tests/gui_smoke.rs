//! Smoke test of the real window: under Xvfb (Mesa's software OpenGL),
//! `armplan gui --screenshot` renders the initial scene and, after planning
//! and executing, the final scene; both must be real pictures (many
//! colours, the window's size) and differ from each other.

mod gui_support;

use std::process::Command;

use gui_support::{armplan, gui_tools_present, read_png, scenario, Scratch};

fn screenshot(out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(armplan())
        .arg("gui")
        .arg("--scenario")
        .arg(scenario("simple-stack"))
        .args(extra)
        .arg("--screenshot")
        .arg(out)
        .output()
        .expect("run xvfb-run")
}

#[test]
fn initial_and_final_screenshots_are_real_and_differ() {
    if !gui_tools_present(&["xvfb-run", "Xvfb"]) {
        return;
    }
    let dir = Scratch::new("gui-smoke");
    let initial = dir.0.join("initial.png");
    let last = dir.0.join("final.png");
    let out = screenshot(&initial, &[]);
    assert!(
        out.status.success(),
        "initial screenshot failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = screenshot(&last, &["--after", "plan,execute"]);
    assert!(
        out.status.success(),
        "plan and execute failed (exit {:?}): {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    let a = read_png(&initial);
    let b = read_png(&last);
    assert_eq!((a.width, a.height), (1280, 800));
    assert!(
        a.colours() > 100,
        "initial picture looks blank: {} colours",
        a.colours()
    );
    assert!(
        b.colours() > 100,
        "final picture looks blank: {} colours",
        b.colours()
    );
    // Every pixel opaque.
    assert!(a.rgba.chunks_exact(4).all(|p| p[3] == 255));
    let diff = a.difference(&b);
    assert!(diff > 0.01, "the scenes barely differ: {:.4}", diff);
}

#[test]
fn an_unwritable_screenshot_path_is_an_error_not_a_crash() {
    if !gui_tools_present(&["xvfb-run", "Xvfb"]) {
        return;
    }
    let out = screenshot(std::path::Path::new("/nonexistent-dir/x.png"), &[]);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cannot write /nonexistent-dir/x.png"), "{err}");
}

/// A long error message wraps inside the panel: error lines are bold, and
/// wrapping measures them in the bold face, so no red text reaches the
/// window's right edge (the panel keeps a margin of about 9 pixels).
#[test]
fn long_error_messages_wrap_inside_the_panel() {
    if !gui_tools_present(&["xvfb-run", "Xvfb"]) {
        return;
    }
    let dir = Scratch::new("gui-wrap");
    let out_png = dir.0.join("fragile.png");
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/bad_scenarios/goal-fragile.toml"
    );
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(armplan())
        .args([
            "gui",
            "--scenario",
            scenario,
            "--after",
            "plan",
            "--screenshot",
        ])
        .arg(&out_png)
        .output()
        .expect("run xvfb-run");
    assert!(
        out.status.success(),
        "screenshot failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let p = read_png(&out_png);
    // The error colour (198, 40, 40) and its anti-aliased edges.
    let red = |x: u32, y: u32| {
        let i = 4 * (y * p.width + x) as usize;
        let (r, g, b) = (p.rgba[i], p.rgba[i + 1], p.rgba[i + 2]);
        r > 140 && g < 110 && b < 110 && r > g + 60
    };
    let panel_red = (p.width - 380..p.width)
        .flat_map(|x| (0..p.height).map(move |y| (x, y)))
        .filter(|&(x, y)| red(x, y))
        .count();
    assert!(
        panel_red > 100,
        "no error message in the panel ({panel_red} red pixels)"
    );
    let edge = p.width - 6;
    let at_edge: Vec<(u32, u32)> = (edge..p.width)
        .flat_map(|x| (0..p.height).map(move |y| (x, y)))
        .filter(|&(x, y)| red(x, y))
        .collect();
    assert!(
        at_edge.is_empty(),
        "red text reaches the window edge at {:?}",
        &at_edge[..at_edge.len().min(5)]
    );
}
