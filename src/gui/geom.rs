//! Plain 2D geometry shared by the pure GUI layers: points, rectangles,
//! colours and easing.
//!
//! The layout, animation and app modules compute with these types so that
//! they never import macroquad and can be unit-tested without a window;
//! `draw.rs` converts them to macroquad's types at the last moment.
//! Coordinates are window pixels, y growing downwards (macroquad's screen
//! space).

/// A point (or vector) in window pixels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pt {
    pub x: f32,
    pub y: f32,
}

impl Pt {
    pub const fn new(x: f32, y: f32) -> Pt {
        Pt { x, y }
    }

    pub fn lerp(self, to: Pt, t: f32) -> Pt {
        Pt::new(lerp(self.x, to.x, t), lerp(self.y, to.y, t))
    }

    #[cfg(test)]
    pub fn dist(self, other: Pt) -> f32 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2)).sqrt()
    }
}

/// An axis-aligned rectangle: top-left corner and size.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rect {
    pub x: f32,
    pub y: f32,
    pub w: f32,
    pub h: f32,
}

impl Rect {
    pub const fn new(x: f32, y: f32, w: f32, h: f32) -> Rect {
        Rect { x, y, w, h }
    }

    /// The rectangle of size `w` × `h` centred on `c`.
    pub fn centred(c: Pt, w: f32, h: f32) -> Rect {
        Rect::new(c.x - w / 2.0, c.y - h / 2.0, w, h)
    }

    pub fn right(&self) -> f32 {
        self.x + self.w
    }

    pub fn bottom(&self) -> f32 {
        self.y + self.h
    }

    pub fn centre(&self) -> Pt {
        Pt::new(self.x + self.w / 2.0, self.y + self.h / 2.0)
    }

    /// The middle of the top edge.
    pub fn top_centre(&self) -> Pt {
        Pt::new(self.x + self.w / 2.0, self.y)
    }

    pub fn contains(&self, p: Pt) -> bool {
        p.x >= self.x && p.x < self.right() && p.y >= self.y && p.y < self.bottom()
    }

    /// The rectangle shrunk by `d` on every side (never below zero size).
    pub fn inset(&self, d: f32) -> Rect {
        let dx = d.min(self.w / 2.0);
        let dy = d.min(self.h / 2.0);
        Rect::new(
            self.x + dx,
            self.y + dy,
            self.w - 2.0 * dx,
            self.h - 2.0 * dy,
        )
    }

    pub fn lerp(&self, to: &Rect, t: f32) -> Rect {
        Rect::new(
            lerp(self.x, to.x, t),
            lerp(self.y, to.y, t),
            lerp(self.w, to.w, t),
            lerp(self.h, to.h, t),
        )
    }

    /// Splits off the top `h` pixels: `(top, rest)`.
    pub fn split_top(&self, h: f32) -> (Rect, Rect) {
        let h = h.clamp(0.0, self.h);
        (
            Rect::new(self.x, self.y, self.w, h),
            Rect::new(self.x, self.y + h, self.w, self.h - h),
        )
    }

    /// Splits off the left `w` pixels: `(left, rest)`.
    pub fn split_left(&self, w: f32) -> (Rect, Rect) {
        let w = w.clamp(0.0, self.w);
        (
            Rect::new(self.x, self.y, w, self.h),
            Rect::new(self.x + w, self.y, self.w - w, self.h),
        )
    }
}

/// An RGBA colour, components in 0..=1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgba {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}

impl Rgba {
    pub const fn new(r: f32, g: f32, b: f32, a: f32) -> Rgba {
        Rgba { r, g, b, a }
    }

    /// From 8-bit components, opaque.
    pub const fn rgb8(r: u8, g: u8, b: u8) -> Rgba {
        Rgba::new(r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0)
    }

    pub fn from_model(c: workshop::world::Colour) -> Rgba {
        Rgba::rgb8(c.r, c.g, c.b)
    }

    pub fn with_alpha(self, a: f32) -> Rgba {
        Rgba { a, ..self }
    }

    /// Mixes towards white (`t > 0`) or black (`t < 0`).
    pub fn shade(self, t: f32) -> Rgba {
        let target = if t >= 0.0 { 1.0 } else { 0.0 };
        let t = t.abs().min(1.0);
        Rgba::new(
            lerp(self.r, target, t),
            lerp(self.g, target, t),
            lerp(self.b, target, t),
            self.a,
        )
    }

    /// Relative luminance, to pick a legible label colour on a block.
    pub fn luminance(self) -> f32 {
        0.2126 * self.r + 0.7152 * self.g + 0.0722 * self.b
    }
}

pub fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

/// Smooth start and stop on 0..=1 (clamped outside).
pub fn smoothstep(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rect_queries_and_splits() {
        let r = Rect::new(10.0, 20.0, 100.0, 50.0);
        assert!(r.contains(Pt::new(10.0, 20.0)));
        assert!(!r.contains(Pt::new(110.0, 30.0)));
        assert_eq!(r.centre(), Pt::new(60.0, 45.0));
        let (top, rest) = r.split_top(10.0);
        assert_eq!(top, Rect::new(10.0, 20.0, 100.0, 10.0));
        assert_eq!(rest, Rect::new(10.0, 30.0, 100.0, 40.0));
        let (left, rest) = r.split_left(200.0);
        assert_eq!(left, r);
        assert_eq!(rest.w, 0.0);
        assert_eq!(r.inset(30.0), Rect::new(40.0, 45.0, 40.0, 0.0));
    }

    #[test]
    fn easing_is_clamped_and_symmetric() {
        assert_eq!(smoothstep(-1.0), 0.0);
        assert_eq!(smoothstep(0.5), 0.5);
        assert_eq!(smoothstep(2.0), 1.0);
        assert_eq!(
            Pt::new(0.0, 0.0).lerp(Pt::new(10.0, -4.0), 0.25),
            Pt::new(2.5, -1.0)
        );
    }

    #[test]
    fn shades_move_towards_white_and_black() {
        let c = Rgba::new(0.5, 0.5, 0.5, 1.0);
        assert_eq!(c.shade(1.0), Rgba::new(1.0, 1.0, 1.0, 1.0));
        assert_eq!(c.shade(-1.0), Rgba::new(0.0, 0.0, 0.0, 1.0));
        assert!((c.shade(0.5).r - 0.75).abs() < 1e-6);
    }
}
