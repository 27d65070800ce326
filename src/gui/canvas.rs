//! A recording canvas and the layer cache built on it.
//!
//! Under Xvfb the window is drawn by Mesa's software renderer, which pays
//! for every triangle and every pixel, and most of a frame does not change
//! from one frame to the next: the toolbar, the goal view and the
//! information panel change when the state, the plan or the hovered button
//! does, not 60 times a second. So the drawing code in [`super::draw`] calls
//! the shape functions of this module, which have macroquad's signatures
//! and either draw at once or, inside [`record`], append a [`Cmd`] to a list.
//!
//! [`LayerCache`] keeps the last list drawn into an off-screen texture. Each
//! frame the chrome is recorded again (cheap: no pixels) and compared with
//! that list; only when they differ is the texture redrawn. What is on
//! screen is therefore always exactly what the drawing code asked for this
//! frame: the cache cannot show anything stale, because its key is the
//! drawing itself, not a guess at what the drawing depends on.
//!
//! Set `ARMPLAN_GUI_NO_CACHE=1` to draw every frame directly (to measure
//! the difference with `armplan gui --bench-frames N`).
//!
//! Architecture invariant: the drawing code does not know whether it is
//! being recorded; the only difference between the cached and the direct
//! path is where the pixels go.

use std::cell::RefCell;

use macroquad::camera::{set_camera, set_default_camera, Camera2D};
use macroquad::color::Color;
use macroquad::material::{gl_use_default_material, gl_use_material, load_material, Material};
use macroquad::math::{vec2, Rect as MqRect, Vec2};
use macroquad::miniquad::PipelineParams;
use macroquad::prelude::{
    clear_background, draw_texture_ex, render_target, DrawTextureParams, FilterMode,
    MaterialParams, RenderTarget, ShaderSource,
};
use macroquad::shapes as mq;

/// One drawing call, as recorded.
#[derive(Debug, Clone, PartialEq)]
pub enum Cmd {
    Rect {
        x: f32,
        y: f32,
        w: f32,
        h: f32,
        colour: Color,
    },
    RectLines {
        x: f32,
        y: f32,
        w: f32,
        h: f32,
        thickness: f32,
        colour: Color,
    },
    Circle {
        x: f32,
        y: f32,
        r: f32,
        colour: Color,
    },
    Ellipse {
        x: f32,
        y: f32,
        w: f32,
        h: f32,
        rotation: f32,
        colour: Color,
    },
    Line {
        x1: f32,
        y1: f32,
        x2: f32,
        y2: f32,
        thickness: f32,
        colour: Color,
    },
    Poly {
        x: f32,
        y: f32,
        sides: u8,
        radius: f32,
        rotation: f32,
        colour: Color,
    },
    Triangle {
        v1: Vec2,
        v2: Vec2,
        v3: Vec2,
        colour: Color,
    },
    /// Text, drawn by the text callback given to [`replay`].
    Text(TextRun),
}

/// A piece of text at a baseline position, in one face and size.
#[derive(Debug, Clone, PartialEq)]
pub struct TextRun {
    pub text: String,
    pub x: f32,
    /// The baseline.
    pub y: f32,
    pub size: u16,
    pub colour: Color,
    pub bold: bool,
}

/// Draws one text command.
pub type DrawText<'a> = dyn FnMut(&TextRun) + 'a;

thread_local! {
    static RECORDING: RefCell<Option<Vec<Cmd>>> = const { RefCell::new(None) };
}

/// Runs `f` with every drawing call recorded instead of drawn; returns the
/// calls in order. Recordings do not nest: an inner `record` is an error
/// in the drawing code and records into the inner list only.
pub fn record(f: impl FnOnce()) -> Vec<Cmd> {
    let outer = RECORDING.with(|r| r.replace(Some(Vec::new())));
    f();
    RECORDING.with(|r| r.replace(outer)).unwrap_or_default()
}

/// Whether drawing calls are being recorded now.
#[cfg(test)]
pub fn recording() -> bool {
    RECORDING.with(|r| r.borrow().is_some())
}

/// Records `cmd` if recording and returns `None`; otherwise hands it back
/// to be drawn.
fn intercept(cmd: Cmd) -> Option<Cmd> {
    RECORDING.with(|r| match r.borrow_mut().as_mut() {
        Some(list) => {
            list.push(cmd);
            None
        }
        None => Some(cmd),
    })
}

/// Draws one shape command; text goes to `text`.
fn execute(cmd: &Cmd, text: &mut DrawText<'_>) {
    match *cmd {
        Cmd::Rect { x, y, w, h, colour } => mq::draw_rectangle(x, y, w, h, colour),
        Cmd::RectLines {
            x,
            y,
            w,
            h,
            thickness,
            colour,
        } => mq::draw_rectangle_lines(x, y, w, h, thickness, colour),
        Cmd::Circle { x, y, r, colour } => mq::draw_circle(x, y, r, colour),
        Cmd::Ellipse {
            x,
            y,
            w,
            h,
            rotation,
            colour,
        } => mq::draw_ellipse(x, y, w, h, rotation, colour),
        Cmd::Line {
            x1,
            y1,
            x2,
            y2,
            thickness,
            colour,
        } => mq::draw_line(x1, y1, x2, y2, thickness, colour),
        Cmd::Poly {
            x,
            y,
            sides,
            radius,
            rotation,
            colour,
        } => mq::draw_poly(x, y, sides, radius, rotation, colour),
        Cmd::Triangle { v1, v2, v3, colour } => mq::draw_triangle(v1, v2, v3, colour),
        Cmd::Text(ref run) => text(run),
    }
}

/// Draws recorded commands in order; text goes to `text`.
pub fn replay(cmds: &[Cmd], text: &mut DrawText<'_>) {
    for cmd in cmds {
        execute(cmd, text);
    }
}

/// Records `run` when recording; otherwise hands it back to be drawn.
pub fn text_or_record(run: TextRun) -> Option<TextRun> {
    match intercept(Cmd::Text(run)) {
        Some(Cmd::Text(run)) => Some(run),
        _ => None,
    }
}

fn shape(cmd: Cmd) {
    if let Some(cmd) = intercept(cmd) {
        execute(&cmd, &mut |_| {});
    }
}

pub fn draw_rectangle(x: f32, y: f32, w: f32, h: f32, colour: Color) {
    shape(Cmd::Rect { x, y, w, h, colour });
}

pub fn draw_rectangle_lines(x: f32, y: f32, w: f32, h: f32, thickness: f32, colour: Color) {
    shape(Cmd::RectLines {
        x,
        y,
        w,
        h,
        thickness,
        colour,
    });
}

pub fn draw_circle(x: f32, y: f32, r: f32, colour: Color) {
    shape(Cmd::Circle { x, y, r, colour });
}

pub fn draw_ellipse(x: f32, y: f32, w: f32, h: f32, rotation: f32, colour: Color) {
    shape(Cmd::Ellipse {
        x,
        y,
        w,
        h,
        rotation,
        colour,
    });
}

pub fn draw_line(x1: f32, y1: f32, x2: f32, y2: f32, thickness: f32, colour: Color) {
    shape(Cmd::Line {
        x1,
        y1,
        x2,
        y2,
        thickness,
        colour,
    });
}

pub fn draw_poly(x: f32, y: f32, sides: u8, radius: f32, rotation: f32, colour: Color) {
    shape(Cmd::Poly {
        x,
        y,
        sides,
        radius,
        rotation,
        colour,
    });
}

pub fn draw_triangle(v1: Vec2, v2: Vec2, v3: Vec2, colour: Color) {
    shape(Cmd::Triangle { v1, v2, v3, colour });
}

/// Copies a texture without blending: the cached layer is opaque, and
/// blending it again would lighten the anti-aliased edges of its text
/// (their alpha was already applied when the layer was drawn).
const COPY_VERTEX: &str = r#"#version 100
attribute vec3 position;
attribute vec2 texcoord;
varying lowp vec2 uv;
uniform mat4 Model;
uniform mat4 Projection;
void main() {
    gl_Position = Projection * Model * vec4(position, 1);
    uv = texcoord;
}"#;

const COPY_FRAGMENT: &str = r#"#version 100
varying lowp vec2 uv;
uniform sampler2D Texture;
void main() {
    gl_FragColor = vec4(texture2D(Texture, uv).rgb, 1.0);
}"#;

/// An off-screen copy of one layer, redrawn only when its recording changes.
pub struct LayerCache {
    target: Option<(RenderTarget, u32, u32)>,
    drawn: Option<Vec<Cmd>>,
    copy: Option<Material>,
    /// The framebuffer the layer is read from by [`LayerCache::blit`].
    read_fb: u32,
    /// False when `ARMPLAN_GUI_NO_CACHE` is set: every frame is drawn
    /// directly, to measure what the cache saves.
    enabled: bool,
    /// How many times the layer was redrawn (for tests and the benchmark).
    pub redraws: u64,
}

impl Default for LayerCache {
    fn default() -> Self {
        LayerCache::new()
    }
}

impl LayerCache {
    pub fn new() -> LayerCache {
        let copy = load_material(
            ShaderSource::Glsl {
                vertex: COPY_VERTEX,
                fragment: COPY_FRAGMENT,
            },
            MaterialParams {
                pipeline_params: PipelineParams::default(),
                ..Default::default()
            },
        )
        .ok();
        LayerCache {
            target: None,
            drawn: None,
            copy,
            read_fb: 0,
            enabled: std::env::var_os("ARMPLAN_GUI_NO_CACHE").is_none(),
            redraws: 0,
        }
    }

    /// Draws `cmds` over a `background`-filled window: from the cache when
    /// they are what it holds, otherwise redrawing the cache first.
    /// `text` draws a text command.
    pub fn draw(
        &mut self,
        cmds: Vec<Cmd>,
        width: f32,
        height: f32,
        background: Color,
        text: &mut DrawText<'_>,
    ) {
        if !self.enabled {
            clear_background(background);
            replay(&cmds, text);
            return;
        }
        let (w, h) = (width.max(1.0) as u32, height.max(1.0) as u32);
        let resized = !matches!(&self.target, Some((_, tw, th)) if *tw == w && *th == h);
        if resized {
            let rt = render_target(w, h);
            rt.texture.set_filter(FilterMode::Nearest);
            self.target = Some((rt, w, h));
            self.drawn = None;
        }
        let Some((rt, _, _)) = &self.target else {
            return;
        };
        if self.drawn.as_ref() != Some(&cmds) {
            // The layer is stored the way the window's framebuffer is, so
            // that `blit` copies it as it is; drawn as a quad, it is flipped.
            let mut cam = Camera2D::from_display_rect(MqRect::new(0.0, 0.0, width, height));
            cam.render_target = Some(rt.clone());
            set_camera(&cam);
            clear_background(background);
            replay(&cmds, text);
            set_default_camera();
            self.drawn = Some(cmds);
            self.redraws += 1;
        }
        if Self::blit(&mut self.read_fb, rt) {
            return;
        }
        match &self.copy {
            Some(m) => gl_use_material(m),
            // Blending the layer over its own background colour is the
            // next best thing to copying it.
            None => clear_background(background),
        }
        draw_texture_ex(
            &rt.texture,
            0.0,
            0.0,
            macroquad::color::WHITE,
            DrawTextureParams {
                dest_size: Some(vec2(width, height)),
                flip_y: true,
                ..Default::default()
            },
        );
        if self.copy.is_some() {
            gl_use_default_material();
        }
    }

    /// Copies the layer to the window with `glBlitFramebuffer`: a memory
    /// copy for the software renderer, where drawing it as a textured quad
    /// costs as much as a third of a frame. Returns false (and the caller
    /// draws the quad) when the backend is not OpenGL.
    fn blit(read_fb: &mut u32, rt: &RenderTarget) -> bool {
        use macroquad::miniquad::gl;
        // SAFETY: everything queued is drawn first (`flush`), so the copy
        // lands in order; the framebuffer bindings are restored before
        // macroquad draws again, and the scissor test is off between
        // macroquad's passes.
        unsafe {
            let mut ctx = macroquad::window::get_internal_gl();
            ctx.flush();
            let tex = match ctx
                .quad_context
                .texture_raw_id(rt.texture.raw_miniquad_id())
            {
                macroquad::miniquad::RawId::OpenGl(id) => id,
                #[allow(unreachable_patterns)]
                _ => return false,
            };
            let (w, h) = (rt.texture.width() as i32, rt.texture.height() as i32);
            let mut window_fb: i32 = 0;
            gl::glGetIntegerv(gl::GL_DRAW_FRAMEBUFFER_BINDING, &mut window_fb);
            if *read_fb == 0 {
                gl::glGenFramebuffers(1, read_fb);
            }
            gl::glBindFramebuffer(gl::GL_READ_FRAMEBUFFER, *read_fb);
            gl::glFramebufferTexture2D(
                gl::GL_READ_FRAMEBUFFER,
                gl::GL_COLOR_ATTACHMENT0,
                gl::GL_TEXTURE_2D,
                tex,
                0,
            );
            gl::glBindFramebuffer(gl::GL_DRAW_FRAMEBUFFER, window_fb as u32);
            gl::glBlitFramebuffer(
                0,
                0,
                w,
                h,
                0,
                0,
                w,
                h,
                gl::GL_COLOR_BUFFER_BIT,
                gl::GL_NEAREST,
            );
            gl::glBindFramebuffer(gl::GL_FRAMEBUFFER, window_fb as u32);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recording_captures_calls_in_order_and_draws_nothing() {
        let red = Color::new(1.0, 0.0, 0.0, 1.0);
        let cmds = record(|| {
            draw_rectangle(1.0, 2.0, 3.0, 4.0, red);
            assert!(recording());
            let run = TextRun {
                text: "hi".into(),
                x: 5.0,
                y: 6.0,
                size: 12,
                colour: red,
                bold: true,
            };
            assert!(text_or_record(run).is_none());
            draw_circle(7.0, 8.0, 9.0, red);
        });
        assert!(!recording());
        assert_eq!(cmds.len(), 3);
        assert_eq!(
            cmds[0],
            Cmd::Rect {
                x: 1.0,
                y: 2.0,
                w: 3.0,
                h: 4.0,
                colour: red
            }
        );
        assert!(matches!(&cmds[1], Cmd::Text(t) if t.text == "hi" && t.bold));
        assert!(matches!(cmds[2], Cmd::Circle { r, .. } if r == 9.0));
    }

    #[test]
    fn nested_recordings_restore_the_outer_one() {
        let c = Color::new(0.0, 0.0, 0.0, 1.0);
        let outer = record(|| {
            draw_circle(1.0, 1.0, 1.0, c);
            let inner = record(|| draw_circle(2.0, 2.0, 2.0, c));
            assert_eq!(inner.len(), 1);
            draw_circle(3.0, 3.0, 3.0, c);
        });
        assert_eq!(outer.len(), 2);
    }
}
