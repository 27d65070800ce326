//! Films the window: `armplan gui --record OUT` hands every frame it draws
//! to a [`Recorder`], which encodes them as the file name says.
//!
//! - `.gif`: encoded here with the pure-Rust `gif` crate, so it needs
//!   nothing installed. Frames are scaled down by an integer factor (a box
//!   filter), a frame equal to the one before only lengthens that one's
//!   delay, and a frame that differs is stored as the rectangle that
//!   changed (the rest stays on screen), so still stretches and a few
//!   moving arms cost little.
//! - `.webm`, `.mp4`, `.mkv`: piped as raw RGBA frames into `ffmpeg`
//!   (VP9 or H.264), which must be on `PATH` (Debian: `apt-get install
//!   ffmpeg`); without it the recorder says so before the first frame.
//!
//! Either way the file appears only when the recording is complete: the
//! GIF is written through [`write_atomically`], ffmpeg writes a temporary
//! file in the same folder that is renamed at the end. No macroquad here:
//! frames arrive as top-down RGBA bytes.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};

use workshop::pddl::export::write_atomically;

/// What a finished recording holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    pub path: PathBuf,
    /// Frames handed to the recorder.
    pub frames: u64,
    /// Its length when played.
    pub seconds: f64,
    pub width: u32,
    pub height: u32,
}

enum Sink {
    Gif(GifSink),
    Ffmpeg {
        child: Child,
        stdin: Option<ChildStdin>,
        tmp: PathBuf,
    },
}

/// Encodes frames into a GIF or through ffmpeg.
pub struct Recorder {
    path: PathBuf,
    fps: u32,
    scale: u32,
    /// The window's size (frames must keep it).
    in_size: (u32, u32),
    out_size: (u32, u32),
    frames: u64,
    sink: Sink,
}

/// The container a file name asks for.
fn is_video(path: &Path) -> Option<bool> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("gif") => Some(false),
        Some("webm" | "mp4" | "mkv") => Some(true),
        _ => None,
    }
}

/// Whether an `ffmpeg` is on `PATH`.
pub fn have_ffmpeg() -> bool {
    Command::new("ffmpeg")
        .arg("-version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

impl Recorder {
    /// A recorder of frames of `width`×`height` pixels, played at `fps`,
    /// scaled down by `scale` (1 to 8).
    pub fn new(
        path: &Path,
        width: u32,
        height: u32,
        fps: u32,
        scale: u32,
    ) -> Result<Recorder, String> {
        let video = is_video(path).ok_or_else(|| {
            format!(
                "cannot record into {}: the name must end in .gif, .webm, .mp4 or .mkv",
                path.display()
            )
        })?;
        if !(1..=8).contains(&scale) {
            return Err(format!("record scale {scale} is out of range (1 to 8)"));
        }
        if !(1..=60).contains(&fps) {
            return Err(format!(
                "record rate {fps} frames/s is out of range (1 to 60)"
            ));
        }
        // Video encoders want even sizes.
        let even = |n: u32| if video { (n / scale) & !1 } else { n / scale };
        let out_size = (even(width).max(2), even(height).max(2));
        if out_size.0 > u32::from(u16::MAX) || out_size.1 > u32::from(u16::MAX) {
            return Err("the window is too large to record".into());
        }
        let sink = if video {
            ffmpeg(path, out_size, fps)?
        } else {
            Sink::Gif(GifSink::new(out_size, fps)?)
        };
        Ok(Recorder {
            path: path.to_path_buf(),
            fps,
            scale,
            in_size: (width, height),
            out_size,
            frames: 0,
            sink,
        })
    }

    /// Adds one frame: `rgba` holds the window's pixels, top row first.
    pub fn push(&mut self, rgba: &[u8], width: u32, height: u32) -> Result<(), String> {
        if (width, height) != self.in_size || rgba.len() != (width * height * 4) as usize {
            return Err(format!(
                "the window changed size while recording ({}x{} to {width}x{height})",
                self.in_size.0, self.in_size.1
            ));
        }
        let frame = downscale(rgba, self.in_size, self.scale, self.out_size);
        self.frames += 1;
        match &mut self.sink {
            Sink::Gif(g) => g.push(frame),
            Sink::Ffmpeg { stdin, .. } => stdin
                .as_mut()
                .ok_or("ffmpeg's input is closed")?
                .write_all(&frame)
                .map_err(|e| format!("ffmpeg stopped taking frames: {e}")),
        }
    }

    /// Ends the recording and writes the file.
    pub fn finish(self) -> Result<Recording, String> {
        let rec = Recording {
            path: self.path.clone(),
            frames: self.frames,
            seconds: self.frames as f64 / f64::from(self.fps),
            width: self.out_size.0,
            height: self.out_size.1,
        };
        match self.sink {
            Sink::Gif(g) => {
                let bytes = g.finish()?;
                write_atomically(&self.path, bytes)
                    .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
            }
            Sink::Ffmpeg { child, stdin, tmp } => {
                drop(stdin);
                let out = child
                    .wait_with_output()
                    .map_err(|e| format!("ffmpeg: {e}"))?;
                if !out.status.success() {
                    let _ = std::fs::remove_file(&tmp);
                    return Err(format!(
                        "ffmpeg failed ({}): {}",
                        out.status,
                        String::from_utf8_lossy(&out.stderr).trim()
                    ));
                }
                std::fs::rename(&tmp, &self.path)
                    .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
            }
        }
        Ok(rec)
    }
}

/// Starts ffmpeg writing `path`'s container to a temporary file beside it.
fn ffmpeg(path: &Path, (w, h): (u32, u32), fps: u32) -> Result<Sink, String> {
    if !have_ffmpeg() {
        return Err(format!(
            "cannot record {}: ffmpeg is not installed (apt-get install ffmpeg), \
             or record a .gif, which needs nothing",
            path.display()
        ));
    }
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("webm");
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let tmp = dir.join(format!(".{name}.{}.tmp.{ext}", std::process::id()));
    // VP9 with the realtime deadline: the default one encodes only a few
    // frames per second of a 1280x800 window on a small machine.
    let codec: &[&str] = if ext.eq_ignore_ascii_case("webm") {
        &[
            "-c:v",
            "libvpx-vp9",
            "-b:v",
            "0",
            "-crf",
            "36",
            "-row-mt",
            "1",
            "-deadline",
            "realtime",
            "-cpu-used",
            "8",
        ]
    } else {
        &["-c:v", "libx264", "-preset", "veryfast", "-crf", "23"]
    };
    let mut child = Command::new("ffmpeg")
        .args(["-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo"])
        .args(["-pix_fmt", "rgba", "-s", &format!("{w}x{h}")])
        .args(["-r", &fps.to_string(), "-i", "-"])
        .args(codec)
        .args(["-pix_fmt", "yuv420p"])
        .arg(&tmp)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start ffmpeg: {e}"))?;
    let stdin = child.stdin.take();
    Ok(Sink::Ffmpeg { child, stdin, tmp })
}

/// Scales `rgba` (`size`) down by `k` into `out` pixels: each output
/// pixel is the mean of its k×k input pixels.
fn downscale(rgba: &[u8], size: (u32, u32), k: u32, out: (u32, u32)) -> Vec<u8> {
    if k == 1 && size == out {
        return rgba.to_vec();
    }
    let (w, k, ow, oh) = (size.0 as usize, k as usize, out.0 as usize, out.1 as usize);
    let mut px = vec![0u8; ow * oh * 4];
    let n = (k * k) as u32;
    for y in 0..oh {
        for x in 0..ow {
            let mut sum = [0u32; 4];
            for dy in 0..k {
                let row = (y * k + dy) * w;
                for dx in 0..k {
                    let i = (row + x * k + dx) * 4;
                    for c in 0..4 {
                        sum[c] += u32::from(rgba[i + c]);
                    }
                }
            }
            let o = (y * ow + x) * 4;
            for c in 0..4 {
                px[o + c] = ((sum[c] + n / 2) / n) as u8;
            }
        }
    }
    px
}

/// A GIF in memory, one frame held back until its delay is known.
struct GifSink {
    encoder: gif::Encoder<Vec<u8>>,
    size: (u32, u32),
    fps: u32,
    /// Frames handed in so far, and the centisecond at which the held
    /// frame started: delays are rounded on the running total, so the
    /// GIF's length stays that of the frames.
    frames: u64,
    held: Option<Held>,
    /// The picture on screen once the held frame is shown.
    screen: Vec<u8>,
}

struct Held {
    /// The changed rectangle: x, y, w, h.
    rect: (u32, u32, u32, u32),
    pixels: Vec<u8>,
    start_cs: u64,
}

impl GifSink {
    fn new(size: (u32, u32), fps: u32) -> Result<GifSink, String> {
        let mut encoder = gif::Encoder::new(Vec::new(), size.0 as u16, size.1 as u16, &[])
            .map_err(|e| format!("gif: {e}"))?;
        encoder
            .set_repeat(gif::Repeat::Infinite)
            .map_err(|e| format!("gif: {e}"))?;
        Ok(GifSink {
            encoder,
            size,
            fps,
            frames: 0,
            held: None,
            screen: Vec::new(),
        })
    }

    fn centiseconds(&self, frames: u64) -> u64 {
        (frames * 100 + u64::from(self.fps) / 2) / u64::from(self.fps)
    }

    fn push(&mut self, frame: Vec<u8>) -> Result<(), String> {
        let now = self.centiseconds(self.frames);
        self.frames += 1;
        let rect = if self.screen.is_empty() {
            Some((0, 0, self.size.0, self.size.1))
        } else {
            changed(&self.screen, &frame, self.size)
        };
        let Some(rect) = rect else {
            return Ok(()); // the same picture: the held frame lasts longer
        };
        self.write_held(now)?;
        self.held = Some(Held {
            rect,
            pixels: crop(&frame, self.size, rect),
            start_cs: now,
        });
        self.screen = frame;
        Ok(())
    }

    /// Writes the held frame, shown until `until_cs`.
    fn write_held(&mut self, until_cs: u64) -> Result<(), String> {
        let Some(mut h) = self.held.take() else {
            return Ok(());
        };
        let (x, y, w, hh) = h.rect;
        let mut f = gif::Frame::from_rgba_speed(w as u16, hh as u16, &mut h.pixels, 10);
        f.left = x as u16;
        f.top = y as u16;
        f.delay = until_cs
            .saturating_sub(h.start_cs)
            .clamp(1, u64::from(u16::MAX)) as u16;
        f.dispose = gif::DisposalMethod::Keep;
        self.encoder
            .write_frame(&f)
            .map_err(|e| format!("gif: {e}"))
    }

    fn finish(mut self) -> Result<Vec<u8>, String> {
        if self.frames == 0 {
            return Err("nothing was recorded".into());
        }
        let end = self.centiseconds(self.frames);
        self.write_held(end)?;
        self.encoder.into_inner().map_err(|e| format!("gif: {e}"))
    }
}

/// The smallest rectangle outside of which `a` and `b` are equal, or
/// `None` when they are equal.
fn changed(a: &[u8], b: &[u8], (w, h): (u32, u32)) -> Option<(u32, u32, u32, u32)> {
    let (w, h) = (w as usize, h as usize);
    let row = |y: usize| a[y * w * 4..(y + 1) * w * 4] != b[y * w * 4..(y + 1) * w * 4];
    let top = (0..h).find(|&y| row(y))?;
    let bottom = (0..h).rev().find(|&y| row(y)).unwrap_or(top);
    let col = |x: usize| {
        (top..=bottom).any(|y| {
            let i = (y * w + x) * 4;
            a[i..i + 4] != b[i..i + 4]
        })
    };
    let left = (0..w).find(|&x| col(x)).unwrap_or(0);
    let right = (0..w).rev().find(|&x| col(x)).unwrap_or(left);
    Some((
        left as u32,
        top as u32,
        (right - left + 1) as u32,
        (bottom - top + 1) as u32,
    ))
}

fn crop(rgba: &[u8], (w, _): (u32, u32), (x, y, cw, ch): (u32, u32, u32, u32)) -> Vec<u8> {
    let (w, x, y, cw, ch) = (w as usize, x as usize, y as usize, cw as usize, ch as usize);
    let mut out = Vec::with_capacity(cw * ch * 4);
    for r in y..y + ch {
        out.extend_from_slice(&rgba[(r * w + x) * 4..(r * w + x + cw) * 4]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(w: u32, h: u32, c: [u8; 4]) -> Vec<u8> {
        c.iter()
            .copied()
            .cycle()
            .take((w * h * 4) as usize)
            .collect()
    }

    #[test]
    fn downscaling_averages_each_block() {
        // 2x2 → 1x1: the mean of 0, 100, 200 and 100 is 100.
        let px = [
            0, 0, 0, 255, 100, 100, 100, 255, 200, 200, 200, 255, 100, 100, 100, 255,
        ];
        assert_eq!(downscale(&px, (2, 2), 2, (1, 1)), vec![100, 100, 100, 255]);
    }

    #[test]
    fn the_changed_rectangle_is_the_smallest() {
        let a = solid(4, 3, [0, 0, 0, 255]);
        let mut b = a.clone();
        assert_eq!(changed(&a, &b, (4, 3)), None);
        // Pixels (1, 1) and (2, 2) change.
        for (x, y) in [(1, 1), (2, 2)] {
            b[(y * 4 + x) * 4] = 9;
        }
        assert_eq!(changed(&a, &b, (4, 3)), Some((1, 1, 2, 2)));
        assert_eq!(crop(&b, (4, 3), (1, 1, 2, 2))[0], 9);
    }

    #[test]
    fn a_gif_holds_the_distinct_frames_with_their_delays() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.gif");
        let mut r = Recorder::new(&path, 8, 6, 10, 2).unwrap();
        let black = solid(8, 6, [0, 0, 0, 255]);
        let mut white_corner = black.clone();
        for y in 0..2 {
            for x in 0..2 {
                white_corner[(y * 8 + x) * 4..(y * 8 + x) * 4 + 3].copy_from_slice(&[255; 3]);
            }
        }
        // 3 black frames, 2 with a white corner, 1 black: 0.6 s at 10 frames/s.
        for f in [&black, &black, &black, &white_corner, &white_corner, &black] {
            r.push(f, 8, 6).unwrap();
        }
        let rec = r.finish().unwrap();
        assert_eq!(rec.frames, 6);
        assert!((rec.seconds - 0.6).abs() < 1e-9);
        assert_eq!((rec.width, rec.height), (4, 3));

        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut d = opts.read_info(std::fs::File::open(&path).unwrap()).unwrap();
        assert_eq!((d.width(), d.height()), (4, 3));
        let mut frames = Vec::new();
        while let Some(f) = d.read_next_frame().unwrap() {
            frames.push((f.left, f.top, f.width, f.height, f.delay, f.buffer[0] > 128));
        }
        // The whole black picture for 0.3 s, the 1x1 corner (scaled) white
        // for 0.2 s, then black again for 0.1 s.
        assert_eq!(frames.len(), 3, "{frames:?}");
        assert_eq!(frames[0], (0, 0, 4, 3, 30, false));
        assert_eq!(frames[1], (0, 0, 1, 1, 20, true));
        assert_eq!(frames[2], (0, 0, 1, 1, 10, false));
    }

    #[test]
    fn bad_names_sizes_and_empty_recordings_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let e = Recorder::new(&dir.path().join("t.png"), 8, 6, 10, 1)
            .err()
            .unwrap();
        assert!(e.contains("must end in .gif"), "{e}");
        assert!(Recorder::new(&dir.path().join("t.gif"), 8, 6, 10, 9).is_err());
        let mut r = Recorder::new(&dir.path().join("t.gif"), 8, 6, 10, 1).unwrap();
        assert!(r.push(&solid(4, 4, [0; 4]), 4, 4).is_err());
        let e = r.finish().err().unwrap();
        assert!(e.contains("nothing was recorded"), "{e}");
        assert!(!dir.path().join("t.gif").exists());
    }
}
