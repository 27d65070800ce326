//! The controls: toolbar and planner widgets, the open menu, and the
//! tooltip of a disabled backend.

use super::*;

/// A widget: its box in the colours of its state, its label and, where
/// there is room, the key that works it.
pub(super) fn draw_widget(fonts: &Fonts, w: &Widget, hover: bool) {
    let r = w.rect;
    let (bg, fg, border) = widget_colours(w, hover);
    let rad = (r.h * 0.22).min(7.0);
    if border.a > 0.0 {
        rounded(r, rad, border);
        rounded(r.inset(1.0), rad - 1.0, bg);
    } else {
        rounded(r, rad, bg);
    }
    let size = w.font;
    let key_w = w
        .key
        .map_or(0.0, |k| fonts.width(k, size * 0.75, false) + size * 0.7);
    draw_widget_label(fonts, w, fg, key_w);
    if let Some(k) = w.key {
        if w.kind != WidgetKind::MenuEntry && r.w > key_w * 1.8 {
            draw_key_hint(fonts, w, k, fg, key_w);
        }
    }
}

/// A widget's background, text and border colours: greyed out when
/// disabled, filled with the accent when active (a light tint for a menu
/// entry), highlighted under the mouse.
fn widget_colours(w: &Widget, hover: bool) -> (Rgba, Rgba, Rgba) {
    match (w.enabled, w.active, w.kind) {
        (false, _, _) => (Rgba::rgb8(241, 243, 245), Rgba::rgb8(173, 181, 189), LINE),
        (true, true, WidgetKind::MenuEntry) => {
            (ACCENT.with_alpha(0.12), INK, ACCENT.with_alpha(0.0))
        }
        (true, true, _) => (ACCENT, Rgba::new(1.0, 1.0, 1.0, 1.0), ACCENT.shade(-0.2)),
        (true, false, WidgetKind::MenuEntry) => (
            if hover {
                Rgba::rgb8(232, 240, 254)
            } else {
                Rgba::new(1.0, 1.0, 1.0, 0.0)
            },
            INK,
            Rgba::new(0.0, 0.0, 0.0, 0.0),
        ),
        (true, false, _) => (
            if hover {
                Rgba::rgb8(232, 240, 254)
            } else {
                Rgba::new(1.0, 1.0, 1.0, 1.0)
            },
            INK,
            if hover {
                ACCENT
            } else {
                Rgba::rgb8(190, 197, 205)
            },
        ),
    }
}

/// A widget's label in `fg`: a dropdown's at the left, fitted, with a down
/// arrow before the key hint; a menu entry's at the left (bold when
/// active); any other centred, together with the key hint of width
/// `key_w`.
fn draw_widget_label(fonts: &Fonts, w: &Widget, fg: Rgba, key_w: f32) {
    let (r, size) = (w.rect, w.font);
    match w.kind {
        WidgetKind::Dropdown => {
            let label = fonts.fit(&w.label, size, r.w - size * 3.8, false);
            fonts.text(
                &label,
                r.x + size * 0.7,
                r.centre().y + size * 0.36,
                size,
                fg,
                false,
            );
            // A small down arrow at the right, then the key.
            let ax = r.right() - size * 1.1 - key_w;
            draw_triangle(
                Vec2::new(ax - size * 0.35, r.centre().y - size * 0.15),
                Vec2::new(ax + size * 0.35, r.centre().y - size * 0.15),
                Vec2::new(ax, r.centre().y + size * 0.25),
                c(fg),
            );
        }
        WidgetKind::MenuEntry => {
            fonts.text(
                &w.label,
                r.x + size * 0.7,
                r.centre().y + size * 0.36,
                size,
                fg,
                w.active,
            );
        }
        _ => {
            let lw = fonts.width(&w.label, size, true);
            let x = r.centre().x - (lw + key_w) / 2.0;
            fonts.text(&w.label, x, r.centre().y + size * 0.36, size, fg, true);
        }
    }
}

/// The key `k` that works a widget, as a small tinted cap: at the right
/// of a dropdown, after the label of any other widget (which
/// [`draw_widget_label`] centred together with it).
fn draw_key_hint(fonts: &Fonts, w: &Widget, k: &str, fg: Rgba, key_w: f32) {
    let (r, size) = (w.rect, w.font);
    let ks = size * 0.75;
    let kw = fonts.width(k, ks, false) + ks * 0.7;
    let lw = if w.kind == WidgetKind::Dropdown {
        0.0
    } else {
        fonts.width(&w.label, size, true)
    };
    let x = if w.kind == WidgetKind::Dropdown {
        r.right() - kw - size * 0.45
    } else {
        r.centre().x - (lw + key_w) / 2.0 + lw + size * 0.45
    };
    let kr = Rect::new(x, r.centre().y - ks * 0.75, kw, ks * 1.5);
    rounded(kr, 3.0, fg.with_alpha(0.12));
    fonts.centred(k, kr, ks, fg.with_alpha(0.8), false);
}

/// Toolbar, panel widgets and the speed slider.
pub(super) fn draw_controls(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt) {
    let l = &ui.layout;
    line(
        Pt::new(0.0, l.toolbar.bottom()),
        Pt::new(l.toolbar.right(), l.toolbar.bottom()),
        1.0,
        LINE,
    );
    // Bars and table rows are drawn by their views.
    for w in ui
        .widgets
        .iter()
        .filter(|w| !matches!(w.kind, WidgetKind::Bar | WidgetKind::Row))
    {
        draw_widget(
            fonts,
            w,
            ui.menu.is_none() && w.enabled && w.rect.contains(mouse),
        );
    }
    // Slider: track, filled part, knob, value.
    let s = ui.slider;
    let f = crate::gui::ui::Ui::slider_fraction(app.speed);
    rounded(Rect::new(s.x, s.centre().y - 3.0, s.w, 6.0), 3.0, LINE);
    rounded(
        Rect::new(s.x, s.centre().y - 3.0, s.w * f, 6.0),
        3.0,
        ACCENT,
    );
    draw_circle(
        s.x + s.w * f,
        s.centre().y,
        s.h * 0.75,
        c(Rgba::new(1.0, 1.0, 1.0, 1.0)),
    );
    draw_circle(s.x + s.w * f, s.centre().y, s.h * 0.75 - 2.0, c(ACCENT));
    let label = format!("speed {:.2}×", app.speed);
    let size = l.font * 0.8;
    let minus = ui
        .widget(crate::gui::app::ButtonId::SpeedDown)
        .map_or(s.x, |w| w.rect.x);
    let w = fonts.width(&label, size, false);
    fonts.text(
        &label,
        minus - w - size * 0.6,
        l.toolbar.centre().y + size * 0.36,
        size,
        MUTED,
        false,
    );
    fonts.flush();
}

/// An open menu, over everything.
pub(super) fn draw_menu(fonts: &Fonts, ui: &Ui, mouse: Pt) {
    let Some(m) = &ui.menu else { return };
    fill(ui.layout.window, Rgba::new(0.0, 0.0, 0.0, 0.12));
    rounded(
        Rect::new(m.rect.x + 3.0, m.rect.y + 4.0, m.rect.w, m.rect.h),
        8.0,
        Rgba::new(0.0, 0.0, 0.0, 0.15),
    );
    rounded(m.rect, 8.0, Rgba::new(1.0, 1.0, 1.0, 1.0));
    let f = ui.layout.font;
    fonts.text(
        &m.title,
        m.rect.x + f * 0.8,
        m.rect.y + f * 1.5,
        f * 0.9,
        MUTED,
        true,
    );
    for (i, e) in m.entries.iter().enumerate() {
        draw_widget(fonts, e, e.rect.contains(mouse));
        if i < 9 {
            let k = format!("{}", i + 1);
            let kw = fonts.width(&k, f * 0.75, false);
            fonts.text(
                &k,
                e.rect.right() - kw - f * 0.6,
                e.rect.centre().y + f * 0.27,
                f * 0.75,
                MUTED,
                false,
            );
        }
    }
}

/// Tooltips, over everything, never cached.
pub(super) fn draw_tooltip(fonts: &Fonts, app: &App, ui: &Ui, mouse: Pt) {
    let l = &ui.layout;
    // Why a disabled backend is disabled, on hover.
    for w in &ui.widgets {
        if w.kind == WidgetKind::Choice && !w.enabled && w.rect.contains(mouse) {
            if let crate::gui::app::ButtonId::Backend(be) = w.id {
                if let Some(why) = app.backends().unavailable(be) {
                    let tf = l.font * 0.8;
                    let width = (l.panel.w - tf * 2.0).max(100.0);
                    let lines = fonts.wrap(why, tf, width - tf * 1.4, false);
                    let h = lines.len() as f32 * tf * 1.35 + tf;
                    let x = (l.window.w - width - 6.0).max(0.0);
                    let r = Rect::new(x, w.rect.bottom() + 4.0, width, h);
                    rounded(r, 6.0, INK.with_alpha(0.92));
                    for (i, t) in lines.iter().enumerate() {
                        fonts.text(
                            t,
                            r.x + tf * 0.7,
                            r.y + tf * (1.25 + 1.35 * i as f32),
                            tf,
                            Rgba::new(1.0, 1.0, 1.0, 1.0),
                            false,
                        );
                    }
                }
            }
        }
    }
}
