//! An animated GIF of a walk: the body as a filled wireframe (left limbs blue, right limbs
//! red, the far side lighter) on the terrain, with a camera that follows the hip and ground
//! marks every 0.5 m so the travel shows.
//!
//! Frames are drawn with tiny-skia (through resvg) and mapped onto the fixed 6×6×6 colour
//! cube, so no quantiser runs and the same clip gives the same bytes; each frame stores only
//! the rectangle that changed since the previous one. GIF delays are whole centiseconds:
//! [`delay_cs`] picks the one nearest the requested frame rate.

use crate::clip::Clip;
use crate::ExportError;
use cpgwalk::body::Pose;
use cpgwalk::terrain::Course;
use cpgwalk::vec2::Vec2;
use cpgwalk::walker::WalkerModel;
use rayon::prelude::*;
use resvg::tiny_skia::{Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Picture options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GifOptions {
    /// Width, px. Default 480.
    pub width: u16,
    /// Height, px. Default 320.
    pub height: u16,
    /// Pixels per metre. Default 150.
    pub pixels_per_metre: f64,
}

impl Default for GifOptions {
    fn default() -> Self {
        GifOptions { width: 480, height: 320, pixels_per_metre: 150.0 }
    }
}

/// The GIF frame delay for a frame rate: `100 / fps` centiseconds, rounded, at least 2
/// (browsers slow shorter delays down). 24 → 4, 30 → 3, 60 and 120 → 2.
pub fn delay_cs(fps: u32) -> u16 {
    ((100.0 / fps.max(1) as f64).round() as u16).max(2)
}

type Rgb = [u8; 3];
const GROUND_FILL: Rgb = [204, 204, 204];
const GROUND_LINE: Rgb = [102, 102, 102];
const GROUND_RIGHT: Rgb = [153, 102, 51];
const TORSO: Rgb = [51, 51, 51];
const LIMB: [Rgb; 2] = [[0, 102, 204], [204, 51, 0]];
const LIMB_FAR: [Rgb; 2] = [[153, 204, 255], [255, 153, 102]];

/// The nearest level (0..=5) of the 6×6×6 cube to each channel value.
fn cube_levels() -> [u8; 256] {
    std::array::from_fn(|v| ((v as u16 + 25) / 51) as u8)
}

/// Index of the nearest colour of the 6×6×6 cube.
#[cfg(test)]
fn cube_index(r: u8, g: u8, b: u8) -> u8 {
    let q = cube_levels();
    q[r as usize] * 36 + q[g as usize] * 6 + q[b as usize]
}

fn palette() -> Vec<u8> {
    let mut p = Vec::with_capacity(256 * 3);
    for i in 0..256u16 {
        let i = i.min(215);
        p.extend([(i / 36) as u8 * 51, (i / 6 % 6) as u8 * 51, (i % 6) as u8 * 51]);
    }
    p
}

fn paint(c: Rgb) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c[0], c[1], c[2], 255);
    p.anti_alias = true;
    p
}

/// Draws one pose with the camera centred on `(cx, cy)` (m).
fn draw(pm: &mut Pixmap, m: &WalkerModel, pose: &Pose, cx: f64, cy: f64, opt: &GifOptions) {
    let (w, h, k) = (opt.width as f64, opt.height as f64, opt.pixels_per_metre);
    let px = |p: Vec2| (((p.x - cx) * k + w / 2.0) as f32, (h / 2.0 - (p.y - cy) * k) as f32);
    let id = Transform::identity();
    pm.fill(Color::WHITE);
    let (x0, x1) = (cx - w / k, cx + w / k);
    let courses: [&Course; 2] = [&m.terrain.left, &m.terrain.right];
    let dual = m.terrain.left != m.terrain.right;
    for (foot, c) in courses.iter().enumerate().take(if dual { 2 } else { 1 }) {
        let mut pts = vec![Vec2::new(x0, c.height(x0))];
        pts.extend(c.vertices_in(x0, x1));
        pts.push(Vec2::new(x1, c.height(x1)));
        let mut pb = PathBuilder::new();
        let (sx, sy) = px(pts[0]);
        pb.move_to(sx, sy);
        for p in &pts[1..] {
            let (x, y) = px(*p);
            pb.line_to(x, y);
        }
        let line = pb.clone().finish();
        if foot == 0 {
            pb.line_to(px(Vec2::new(x1, 0.0)).0, h as f32 + 10.0);
            pb.line_to(sx, h as f32 + 10.0);
            pb.close();
            if let Some(fill) = pb.finish() {
                pm.fill_path(&fill, &paint(GROUND_FILL), FillRule::Winding, id, None);
            }
        }
        let colour = if foot == 0 { GROUND_LINE } else { GROUND_RIGHT };
        if let Some(line) = line {
            pm.stroke_path(&line, &paint(colour), &Stroke { width: 2.0, ..Stroke::default() }, id, None);
        }
        // Marks every 0.5 m.
        let mut pb = PathBuilder::new();
        let mut x = (x0 / 0.5).ceil() * 0.5;
        while x <= x1 {
            let (mx, my) = px(Vec2::new(x, c.height(x)));
            pb.move_to(mx, my);
            pb.line_to(mx, my + 8.0);
            x += 0.5;
        }
        if let Some(marks) = pb.finish() {
            pm.stroke_path(&marks, &paint(colour), &Stroke { width: 2.0, ..Stroke::default() }, id, None);
        }
    }
    let stroke = Stroke { width: 6.0, line_cap: LineCap::Round, line_join: LineJoin::Round, ..Stroke::default() };
    let mut chain = |pts: &[Vec2], c: Rgb| {
        let mut pb = PathBuilder::new();
        let (x, y) = px(pts[0]);
        pb.move_to(x, y);
        for p in &pts[1..] {
            let (x, y) = px(*p);
            pb.line_to(x, y);
        }
        if let Some(path) = pb.finish() {
            pm.stroke_path(&path, &paint(c), &stroke, id, None);
        }
    };
    // Far side (right) first, then the torso, then the near side (left).
    chain(&[pose.neck, pose.elbow[1], pose.hand[1]], LIMB_FAR[1]);
    // A leg ends in its foot (ankle – heel – toe – ankle) when it has one, else at the toe.
    let leg = |s: usize| {
        if (pose.toe[s] - pose.heel[s]).length() >= crate::foot_shape::POINT_FOOT_M {
            vec![pose.hip, pose.knee[s], pose.ankle[s], pose.heel[s], pose.toe[s], pose.ankle[s]]
        } else {
            vec![pose.hip, pose.knee[s], pose.toe[s]]
        }
    };
    chain(&leg(1), LIMB_FAR[1]);
    chain(&[pose.hip, pose.neck, pose.head], TORSO);
    chain(&leg(0), LIMB[0]);
    chain(&[pose.neck, pose.elbow[0], pose.hand[0]], LIMB[0]);
    let (hx, hy) = px(pose.head);
    if let Some(head) = PathBuilder::from_circle(hx, hy, (m.body.head_radius * k) as f32) {
        pm.fill_path(&head, &paint(TORSO), FillRule::Winding, id, None);
    }
}

/// GIF bytes of `clip` (its frame time should be `delay` centiseconds) for walker `m`.
pub fn gif(m: &WalkerModel, clip: &Clip, delay: u16, opt: &GifOptions) -> Result<Vec<u8>, ExportError> {
    let mut out = Vec::new();
    write_gif(m, clip, delay, opt, |_, _| {}, &mut out).map_err(|e| ExportError::Render { what: "GIF", message: e.to_string() })?;
    Ok(out)
}

/// Frames drawn and compressed together: enough for every thread, few enough that a batch's
/// pictures (150 KB each at the default size) stay small.
const BATCH: usize = 64;

/// [`gif()`] written into `out` a batch of frames at a time (an hour's GIF is never held in
/// memory), calling `progress(frames done, frames)` as frames are written (encoding a long walk
/// takes minutes: the CLI shows a bar). The frames of a batch are drawn, differenced and
/// LZW-compressed in parallel (rayon) and written in order: each frame's bytes depend on its
/// picture and the previous one only, so the file is the same with any number of threads.
pub fn write_gif(m: &WalkerModel, clip: &Clip, delay: u16, opt: &GifOptions, mut progress: impl FnMut(u64, u64), out: &mut impl std::io::Write) -> std::io::Result<()> {
    let err = |e: String| std::io::Error::new(std::io::ErrorKind::InvalidInput, e);
    let (w, h) = (opt.width, opt.height);
    if w < 16 || h < 16 || clip.frames.is_empty() {
        return Err(err(format!("{w}×{h} px, {} frames: nothing to draw", clip.frames.len())));
    }
    Pixmap::new(w as u32, h as u32).ok_or_else(|| err("cannot allocate the picture".into()))?;
    let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
    let mut enc = ::gif::Encoder::new(&mut out, w, h, &palette()).map_err(encoding)?;
    enc.set_repeat(::gif::Repeat::Infinite).map_err(encoding)?;
    let mut prev: Option<Vec<u8>> = None;
    let frames = clip.frames.len() as u64;
    for (b, batch) in clip.frames.chunks(BATCH).enumerate() {
        progress((b * BATCH) as u64, frames);
        let pictures: Vec<Vec<u8>> = batch.par_iter().map_init(|| Pixmap::new(w as u32, h as u32), |pm, f| picture(pm.as_mut(), m, f, opt)).collect();
        let encoded: Vec<::gif::Frame<'static>> = (0..pictures.len())
            .into_par_iter()
            .map(|k| {
                let before = if k == 0 { prev.as_deref() } else { Some(pictures[k - 1].as_slice()) };
                let mut frame = changed(&pictures[k], before, w as usize, h as usize, delay);
                frame.make_lzw_pre_encoded();
                frame
            })
            .collect();
        for frame in &encoded {
            enc.write_lzw_pre_encoded_frame(frame).map_err(encoding)?;
        }
        prev = pictures.into_iter().last();
    }
    drop(enc);
    std::io::Write::flush(&mut out)
}

/// Frame `f` drawn and mapped to palette indices, one per pixel (blank if there is no picture:
/// [`write_gif`] checked that one can be allocated).
fn picture(pm: Option<&mut Pixmap>, m: &WalkerModel, f: &crate::clip::Frame, opt: &GifOptions) -> Vec<u8> {
    let Some(pm) = pm else { return vec![0; opt.width as usize * opt.height as usize] };
    let pose = m.pose_of(Vec2::new(f.hip[0], f.hip[1]), &f.angles);
    draw(pm, m, &pose, f.hip[0], f.hip[1], opt);
    let q = cube_levels();
    let mut idx = Vec::with_capacity(pm.data().len() / 4);
    // Most pixels repeat their left neighbour (white sky, grey ground): map each run once.
    let mut last: Option<(&[u8], u8)> = None;
    for p in pm.data().chunks_exact(4) {
        let i = match last {
            Some((l, i)) if l == p => i,
            _ => q[p[0] as usize] * 36 + q[p[1] as usize] * 6 + q[p[2] as usize],
        };
        last = Some((p, i));
        idx.push(i);
    }
    idx
}

fn encoding(e: ::gif::EncodingError) -> std::io::Error {
    match e {
        ::gif::EncodingError::Io(e) => e,
        other => std::io::Error::other(other.to_string()),
    }
}

/// The smallest rectangle of `idx` that differs from `prev` (both `w`×`h`): left, top, right,
/// bottom (exclusive); the whole picture without `prev`, one pixel when nothing changed.
fn changed_rect(idx: &[u8], prev: Option<&[u8]>, w: usize, h: usize) -> (usize, usize, usize, usize) {
    let Some(p) = prev else { return (0, 0, w, h) };
    let row = |y: usize| (&idx[y * w..(y + 1) * w], &p[y * w..(y + 1) * w]);
    let Some(t) = (0..h).find(|&y| row(y).0 != row(y).1) else { return (0, 0, 1, 1) };
    let b = (0..h).rfind(|&y| row(y).0 != row(y).1).map_or(t + 1, |y| y + 1);
    let (mut l, mut r) = (w, 0);
    for y in t..b {
        let (a, c) = row(y);
        if let Some(x) = a.iter().zip(c).position(|(a, c)| a != c) {
            l = l.min(x);
            r = r.max(a.iter().zip(c).rposition(|(a, c)| a != c).unwrap_or(x) + 1);
        }
    }
    (l, t, r, b)
}

/// The GIF frame of the rectangle of `idx` (colour indices, `w`×`h`) that changed since `prev`.
fn changed(idx: &[u8], prev: Option<&[u8]>, w: usize, h: usize, delay: u16) -> ::gif::Frame<'static> {
    let (l, t, r, b) = changed_rect(idx, prev, w, h);
    let mut buf = Vec::with_capacity((r - l) * (b - t));
    for y in t..b {
        buf.extend_from_slice(&idx[y * w + l..y * w + r]);
    }
    ::gif::Frame {
        left: l as u16,
        top: t as u16,
        width: (r - l) as u16,
        height: (b - t) as u16,
        delay,
        dispose: ::gif::DisposalMethod::Keep,
        buffer: buf.into(),
        ..::gif::Frame::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    const WHITE: Rgb = [255, 255, 255];

    /// The changed rectangle, found row by row, is the bounding box of the differing pixels
    /// (what a scan of every pixel gives) for changes anywhere, one or many, or none.
    #[test]
    fn the_changed_rectangle_bounds_every_changed_pixel() {
        let (w, h) = (37, 23);
        let base: Vec<u8> = (0..w * h).map(|i| (i * 7 % 11) as u8).collect();
        let naive = |a: &[u8], b: &[u8]| {
            let mut r = (w, h, 0, 0);
            for i in (0..w * h).filter(|&i| a[i] != b[i]) {
                let (x, y) = (i % w, i / w);
                r = (r.0.min(x), r.1.min(y), r.2.max(x + 1), r.3.max(y + 1));
            }
            if r.2 == 0 { (0, 0, 1, 1) } else { r }
        };
        let mut seed = 12345u64;
        for n in [0, 1, 2, 5, 40, 400] {
            for _ in 0..20 {
                let mut next = base.clone();
                for _ in 0..n {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    let i = (seed >> 33) as usize % (w * h);
                    next[i] = next[i].wrapping_add(1 + (seed >> 60) as u8);
                }
                assert_eq!(changed_rect(&next, Some(&base), w, h), naive(&next, &base), "{n} changes");
            }
        }
        assert_eq!(changed_rect(&base, None, w, h), (0, 0, w, h));
    }

    /// Frames are drawn and compressed in parallel batches: one thread and three give the same
    /// bytes, across a batch boundary, and the file decodes to every frame.
    #[test]
    fn the_same_bytes_with_any_number_of_threads() {
        let text = "duration = 1.5\ndt = 0.001\n[walker]\n";
        let (_, c) = cpgwalk::compile_scenario_toml(text).unwrap();
        let cpgwalk::Compiled::Walker(m) = c else { panic!("a walker") };
        let clip = crate::anim::clip_every(&m, 0.02).unwrap();
        assert!(clip.frames.len() > BATCH, "{} frames", clip.frames.len());
        let opt = GifOptions { width: 96, height: 64, pixels_per_metre: 40.0 };
        let with = |threads: usize| rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(|| gif(&m, &clip, 2, &opt).unwrap());
        let one = with(1);
        assert!(one == with(3), "1 and 3 threads differ");
        let mut decoder = ::gif::DecodeOptions::new().read_info(one.as_slice()).unwrap();
        let mut frames = 0;
        while decoder.read_next_frame().unwrap().is_some() {
            frames += 1;
        }
        assert_eq!(frames, clip.frames.len());
    }

    #[test]
    fn delays_and_palette() {
        assert_eq!([24, 30, 60, 120].map(delay_cs), [4, 3, 2, 2]);
        let p = palette();
        for c in [WHITE, GROUND_FILL, GROUND_LINE, GROUND_RIGHT, TORSO, LIMB[0], LIMB[1], LIMB_FAR[0], LIMB_FAR[1]] {
            let i = cube_index(c[0], c[1], c[2]) as usize * 3;
            assert_eq!(&p[i..i + 3], &c, "the drawing colours are exact palette entries");
        }
    }
}
