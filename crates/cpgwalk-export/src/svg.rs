//! The paper-style waveform figure: θ_out and θ over time, one panel per PG, disturbance
//! windows shaded, schedule changes marked, axes in seconds and radians.

use crate::ExportError;
use cpgwalk::{Model, Output};
use plotters::prelude::*;

const PANEL_H: u32 = 220;
const WIDTH: u32 = 960;
const OUT_COLOR: RGBColor = RGBColor(31, 90, 180);
const THETA_COLOR: RGBColor = RGBColor(220, 110, 20);

/// Reduces a polyline to at most two points (the minimum and the maximum, in time order) per
/// bucket, so long runs stay small without losing peaks: `buckets` is about the plot width in
/// pixels.
pub fn decimate(t: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    if n <= 2 * buckets.max(1) {
        return t.iter().copied().zip(y.iter().copied()).take(n).collect();
    }
    let mut out = Vec::with_capacity(2 * buckets + 2);
    for b in 0..buckets {
        let (lo, hi) = (b * n / buckets, ((b + 1) * n / buckets).max(b * n / buckets + 1));
        let (mut imin, mut imax) = (lo, lo);
        for j in lo..hi {
            if y[j] < y[imin] {
                imin = j;
            }
            if y[j] > y[imax] {
                imax = j;
            }
        }
        let (a, c) = if imin <= imax { (imin, imax) } else { (imax, imin) };
        out.push((t[a], y[a]));
        if c != a {
            out.push((t[c], y[c]));
        }
    }
    out
}

fn render_err(e: impl std::fmt::Display) -> ExportError {
    ExportError::Render { what: "waveforms.svg", message: e.to_string() }
}

/// SVG text of the waveform figure of a run.
pub fn waveforms(model: &Model, run: &Output) -> Result<String, ExportError> {
    let n = model.pgs.len();
    let t = run.column("t").unwrap_or_default();
    let mut buf = String::new();
    {
        let height = PANEL_H * n as u32 + 40;
        let root = SVGBackend::with_string(&mut buf, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(render_err)?;
        let title = crate::title::figure_title(&model.name, "cpgwalk run");
        let (top, body) = root.split_vertically(40);
        top.titled(&title, ("sans-serif", 20)).map_err(render_err)?;
        let panels = body.split_evenly((n, 1));
        for (i, (pg, area)) in model.pgs.iter().zip(panels.iter()).enumerate() {
            let out = run.column(&format!("{}.out", pg.name)).unwrap_or_default();
            let theta = run.column(&format!("{}.theta", pg.name)).unwrap_or_default();
            let (lo, hi) = out.iter().chain(&theta).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
            let pad = 0.08 * (hi - lo).max(1e-3);
            let (lo, hi) = (lo - pad, hi + pad);
            let fb = if pg.feedback { "feedback on" } else { "feedback off" };
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{}  ({fb})", pg.name), ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(36)
                .y_label_area_size(56)
                .build_cartesian_2d(0.0..model.duration, lo..hi)
                .map_err(render_err)?;
            chart.configure_mesh().x_desc("t [s]").y_desc("angle [rad]").light_line_style(RGBColor(235, 235, 235)).draw().map_err(render_err)?;
            let windows = model.disturbances.iter().filter(|d| d.pg == i).map(|d| Rectangle::new([(d.start, lo), (d.end, hi)], RGBColor(120, 120, 120).mix(0.18).filled()));
            chart.draw_series(windows).map_err(render_err)?;
            let marks = model
                .schedule
                .iter()
                .filter(|s| s.pg == i)
                .map(|s| PathElement::new(vec![(model.time(s.at_step), lo), (model.time(s.at_step), hi)], RGBColor(150, 40, 150).mix(0.6)));
            chart.draw_series(marks).map_err(render_err)?;
            chart
                .draw_series(LineSeries::new(decimate(&t, &theta, WIDTH as usize), THETA_COLOR.stroke_width(1)))
                .map_err(render_err)?
                .label("θ (joint angle)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], THETA_COLOR));
            chart
                .draw_series(LineSeries::new(decimate(&t, &out, WIDTH as usize), OUT_COLOR.stroke_width(2)))
                .map_err(render_err)?
                .label("θ_out (PG output)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], OUT_COLOR.stroke_width(2)));
            chart.configure_series_labels().position(SeriesLabelPosition::UpperRight).background_style(WHITE.mix(0.85)).border_style(BLACK.mix(0.3)).draw().map_err(render_err)?;
        }
        root.present().map_err(render_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::decimate;

    #[test]
    fn decimation_keeps_extremes_and_order() {
        let t: Vec<f64> = (0..10_000).map(|i| i as f64 * 0.001).collect();
        let y: Vec<f64> = t.iter().map(|&t| (7.0 * t).sin() + if (t - 4.321).abs() < 0.0005 { 5.0 } else { 0.0 }).collect();
        let d = decimate(&t, &y, 100);
        assert!(d.len() <= 200);
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0));
        let max = d.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(max, y.iter().copied().fold(f64::MIN, f64::max), "the spike survives");
        let short = decimate(&t[..50], &y[..50], 100);
        assert_eq!(short.len(), 50);
    }
}
