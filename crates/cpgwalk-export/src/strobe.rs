//! The paper-style strobe picture of a walk: the pose drawn as a wireframe every `interval`
//! seconds, coloured by time (blue → red), on the terrain, with metres on the axes.

use crate::ExportError;
use cpgwalk::terrain::Course;
use cpgwalk::walker::WalkerModel;
use cpgwalk::Output;
use plotters::prelude::*;

/// Options of the strobe picture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrobeOptions {
    /// Time between drawn poses, s. Default 0.1.
    pub interval: f64,
    /// Draw the arms. Default false (the paper omits them after its Fig. 8).
    pub arms: bool,
    /// Pixels per metre. Default 160.
    pub scale: f64,
}

impl Default for StrobeOptions {
    fn default() -> Self {
        StrobeOptions { interval: 0.1, arms: false, scale: 160.0 }
    }
}

fn render_err(e: impl std::fmt::Display) -> ExportError {
    ExportError::Render { what: "strobe.svg", message: e.to_string() }
}

fn ground_line(c: &Course, x0: f64, x1: f64) -> Vec<(f64, f64)> {
    let mut v = vec![(x0, c.height(x0))];
    v.extend(c.vertices_in(x0, x1).map(|p| (p.x, p.y)));
    v.push((x1, c.height(x1)));
    v
}

/// SVG text of the strobe picture of a walker run.
pub fn strobe(m: &WalkerModel, run: &Output, opt: &StrobeOptions) -> Result<String, ExportError> {
    let col = |n: &str| run.column(n).unwrap_or_default();
    let t = col("t");
    let names = ["hip", "knee_l", "knee_r", "toe_l", "toe_r", "neck", "head", "elbow_l", "elbow_r", "hand_l", "hand_r", "heel_l", "heel_r", "ankle_l", "ankle_r"];
    let pts: Vec<(Vec<f64>, Vec<f64>)> = names.iter().map(|n| (col(&format!("{n}_x")), col(&format!("{n}_y")))).collect();
    let p = |k: usize, i: usize| (pts[k].0[i], pts[k].1[i]);
    // Which rows to draw: the first row at or after each multiple of the interval.
    let mut rows = Vec::new();
    let mut next = 0.0;
    for (i, &ti) in t.iter().enumerate() {
        if ti + 1e-9 >= next {
            rows.push(i);
            next += opt.interval;
        }
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &i in &rows {
        for k in 0..names.len() {
            let (x, y) = p(k, i);
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if !x0.is_finite() {
        return Err(render_err("no poses to draw"));
    }
    let (x0, x1) = (x0 - 0.4, x1 + 0.4);
    for c in [&m.terrain.left, &m.terrain.right] {
        for (_, y) in ground_line(c, x0, x1) {
            y0 = y0.min(y);
        }
    }
    let (y0, y1) = (y0 - 0.15, y1 + m.body.head_radius + 0.15);
    let w = ((x1 - x0) * opt.scale).clamp(300.0, 16000.0) as u32 + 80;
    let h = ((y1 - y0) * opt.scale).clamp(150.0, 8000.0) as u32 + 70;
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(render_err)?;
        let title = crate::title::figure_title(&m.net.name, "cpgwalk walk");
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{title}  (poses every {} s)", opt.interval), ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(34)
            .y_label_area_size(46)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(render_err)?;
        chart.configure_mesh().x_desc("x [m]").y_desc("y [m]").light_line_style(RGBColor(240, 240, 240)).draw().map_err(render_err)?;
        let dual = m.terrain.left != m.terrain.right;
        chart.draw_series(LineSeries::new(ground_line(&m.terrain.left, x0, x1), RGBColor(90, 90, 90).stroke_width(2))).map_err(render_err)?;
        if dual {
            chart.draw_series(LineSeries::new(ground_line(&m.terrain.right, x0, x1), RGBColor(160, 120, 60).stroke_width(2))).map_err(render_err)?;
        }
        let (t0, t1) = (t.first().copied().unwrap_or(0.0), t.last().copied().unwrap_or(1.0).max(1e-9));
        for &i in &rows {
            let u = ((t[i] - t0) / (t1 - t0)).clamp(0.0, 1.0);
            let color = HSLColor(0.66 * (1.0 - u), 0.85, 0.42).stroke_width(1);
            let seg = |a: usize, b: usize| PathElement::new(vec![p(a, i), p(b, i)], color);
            let mut lines = Vec::new();
            for (knee, toe, heel, ankle) in [(1, 3, 11, 13), (2, 4, 12, 14)] {
                // A foot (heel – ankle – toe) when it has one, else the shank to the toe.
                lines.push(seg(0, knee));
                let (a, b) = (p(toe, i), p(heel, i));
                if (a.0 - b.0).hypot(a.1 - b.1) >= crate::foot_shape::POINT_FOOT_M {
                    lines.extend([seg(knee, ankle), seg(ankle, heel), seg(heel, toe), seg(toe, ankle)]);
                } else {
                    lines.push(seg(knee, toe));
                }
            }
            lines.push(seg(0, 5));
            if opt.arms {
                lines.extend([seg(5, 7), seg(7, 9), seg(5, 8), seg(8, 10)]);
            }
            chart.draw_series(lines).map_err(render_err)?;
            let r = (m.body.head_radius * opt.scale).max(2.0) as i32;
            chart.draw_series(std::iter::once(Circle::new(p(6, i), r, color))).map_err(render_err)?;
        }
        let steps = run.walker_metrics().map_or(&[][..], |w| &w.steps[..]);
        let contacts = steps.iter().map(|s| Circle::new((s.x, s.y), 3, BLACK.filled()));
        chart.draw_series(contacts).map_err(render_err)?;
        root.present().map_err(render_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A foot (heel, ankle and toe apart) is drawn as ankle–heel–toe–ankle from the knee: six
    /// more segments per pose than a point foot's knee–toe line, two legs per pose.
    #[test]
    fn a_foot_is_drawn_when_the_rows_have_one() {
        let (_, c) = cpgwalk::compile_scenario_toml("duration = 2.0\n[walker]\n").unwrap();
        let cpgwalk::Compiled::Walker(m) = &c else { panic!("a walker") };
        let run = c.run(|_, _| {}).unwrap();
        let opt = StrobeOptions { interval: 0.5, ..StrobeOptions::default() };
        let point = strobe(m, &run, &opt).unwrap();
        let mut feet = run.clone();
        let l = feet.layout.clone();
        for row in feet.data.chunks_exact_mut(l.len()) {
            for s in ["l", "r"] {
                let (tx, ty) = (row[l.index(&format!("toe_{s}_x")).unwrap()], row[l.index(&format!("toe_{s}_y")).unwrap()]);
                row[l.index(&format!("heel_{s}_x")).unwrap()] = tx - 0.2;
                row[l.index(&format!("ankle_{s}_x")).unwrap()] = tx - 0.15;
                row[l.index(&format!("ankle_{s}_y")).unwrap()] = ty + 0.07;
            }
        }
        let with_feet = strobe(m, &feet, &opt).unwrap();
        let lines = |s: &str| s.matches("<polyline").count();
        let poses = 5; // t = 0, 0.5, 1, 1.5, 2
        assert_eq!(lines(&with_feet) - lines(&point), 2 * 3 * poses, "{} vs {}", lines(&with_feet), lines(&point));
    }
}
