//! `armplan gui --script FILE --record OUT.gif` in the real window under
//! Xvfb: a short script (plan, execute, a goal drag) is filmed into a GIF
//! whose frames are decoded back; a script with an unknown widget ends with
//! an error naming its line; a script with a syntax error is refused
//! before the window opens. Skips with a `SKIPPED:` line without Xvfb (a
//! failure under `ARMPLAN_REQUIRE_GUI=1`).

mod gui_support;

use std::process::Command;

use gui_support::{armplan, gui_tools_present, scenario, Scratch, Xvfb};

/// One window test at a time: two `Xvfb::start` at once may pick the same
/// display number.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn gui(x: &Xvfb, dir: &Scratch, args: &[&str]) -> std::process::Output {
    Command::new(armplan())
        .current_dir(&dir.0)
        .env("DISPLAY", &x.display)
        .args(["gui", "--size", "640x400", "--scenario"])
        .arg(scenario("simple-stack"))
        .args(args)
        .output()
        .expect("run armplan gui")
}

#[test]
fn a_script_is_filmed_into_a_gif() {
    if !gui_tools_present(&["Xvfb"]) {
        return;
    }
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = Scratch::new("record");
    let script = dir.0.join("s.script");
    std::fs::write(
        &script,
        "caption planning\nclick Plan\nuntil planned 60\nclick Execute\n\
         until executed 60\nclick DefineGoal\ndrag block_a to tray\nwait 0.5\n",
    )
    .unwrap();
    let x = Xvfb::start(640, 400);
    let out = gui(
        &x,
        &dir,
        &[
            "--script",
            "s.script",
            "--record",
            "out.gif",
            "--record-fps",
            "10",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("recorded out.gif: ") && stdout.contains(", 640x400"),
        "{stdout}"
    );

    let mut opts = gif::DecodeOptions::new();
    opts.set_color_output(gif::ColorOutput::RGBA);
    let file = std::fs::File::open(dir.0.join("out.gif")).expect("the gif");
    let mut d = opts.read_info(file).expect("a gif");
    assert_eq!((d.width(), d.height()), (640, 400));
    let (mut frames, mut centiseconds) = (0, 0u32);
    while let Some(f) = d.read_next_frame().expect("a frame") {
        frames += 1;
        centiseconds += u32::from(f.delay);
    }
    // The execution of simple-stack's four steps alone takes seconds: the
    // picture changes many times.
    assert!(frames > 20, "{frames} distinct frames");
    assert!(centiseconds > 300, "{centiseconds} cs");
}

#[test]
fn script_errors_name_their_line() {
    if !gui_tools_present(&["Xvfb"]) {
        return;
    }
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let dir = Scratch::new("record-errors");
    std::fs::write(dir.0.join("bad.script"), "wait 0.1\nclick Nowhere\n").unwrap();
    std::fs::write(dir.0.join("syntax.script"), "wait 0.1\n  jump\n").unwrap();
    let x = Xvfb::start(640, 400);

    let out = gui(&x, &dir, &["--script", "bad.script", "--record", "bad.gif"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("script line 2: no widget `Nowhere` in the window"),
        "{stderr}"
    );
    // The recording of what played is still written.
    assert!(dir.0.join("bad.gif").exists(), "{stderr}");

    let out = gui(&x, &dir, &["--script", "syntax.script"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("syntax.script:2:3: unknown command `jump`"),
        "{stderr}"
    );
}
