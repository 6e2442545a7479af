//! `gait_cycle.svg`: the left leg's hip, knee and ankle over the gait cycle (mean ± s.d. over
//! the steady strides) in front of the normative band ([`crate::gait_cycle::normative`]).

use crate::gait_cycle::{normative, BandCurve, NORMATIVE_SOURCE};
use crate::ExportError;
use cpgwalk::gait_cycle::{Curve, GaitCycle};
use plotters::prelude::*;

const WIDTH: u32 = 960;
const PANEL_H: u32 = 260;
const BAND: RGBColor = RGBColor(150, 150, 150);
const WALKER: RGBColor = RGBColor(31, 90, 180);

fn render_err(e: impl std::fmt::Display) -> ExportError {
    ExportError::Render { what: "gait_cycle.svg", message: e.to_string() }
}

/// The closed outline of `mean ± sd` over `x` (upper edge forward, lower edge back).
fn outline(x: impl Iterator<Item = f64> + Clone, mean: &[f64], sd: &[f64]) -> Vec<(f64, f64)> {
    let up = x.clone().zip(mean.iter().zip(sd)).map(|(x, (m, s))| (x, m + s));
    let down: Vec<(f64, f64)> = x.zip(mean.iter().zip(sd)).map(|(x, (m, s))| (x, m - s)).collect();
    up.chain(down.into_iter().rev()).collect()
}

fn y_range(band: &BandCurve, c: Option<&Curve>) -> (f64, f64) {
    let b = band.iter().flat_map(|r| [r.1 - r.2, r.1 + r.2]);
    let w = c.into_iter().flat_map(|c| c.mean.iter().zip(&c.sd).flat_map(|(m, s)| [m - s, m + s]));
    let (lo, hi) = b.chain(w).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let pad = 0.06 * (hi - lo).max(1.0);
    (lo - pad, hi + pad)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn panel(area: &Area, (name, legend): (&str, SeriesLabelPosition), band: &BandCurve, c: Option<&Curve>, missing: &str) -> Result<(), ExportError> {
    let (lo, hi) = y_range(band, c);
    let caption = if c.is_none() { format!("{name}  ({missing})") } else { name.to_string() };
    let mut chart = ChartBuilder::on(area).caption(caption, ("sans-serif", 15)).margin(8).x_label_area_size(36).y_label_area_size(56).build_cartesian_2d(0.0..100.0, lo..hi).map_err(render_err)?;
    chart.configure_mesh().x_desc("gait cycle [%] (left heel strike to the next)").y_desc("angle [°]").light_line_style(RGBColor(235, 235, 235)).draw().map_err(render_err)?;
    let (m, s): (Vec<f64>, Vec<f64>) = band.iter().map(|r| (r.1, r.2)).unzip();
    chart
        .draw_series(std::iter::once(Polygon::new(outline(band.iter().map(|r| r.0), &m, &s), BAND.mix(0.3).filled())))
        .map_err(render_err)?
        .label("normative mean ± 1 s.d.")
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 18, y + 5)], BAND.mix(0.3).filled()));
    chart.draw_series(LineSeries::new(band.iter().map(|r| (r.0, r.1)), BAND.stroke_width(1))).map_err(render_err)?;
    if let Some(c) = c {
        let x = (0..c.mean.len()).map(|i| i as f64);
        chart.draw_series(std::iter::once(Polygon::new(outline(x.clone(), &c.mean, &c.sd), WALKER.mix(0.2).filled()))).map_err(render_err)?;
        chart
            .draw_series(LineSeries::new(x.zip(c.mean.iter().copied()), WALKER.stroke_width(2)))
            .map_err(render_err)?
            .label("walker mean ± 1 s.d.")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], WALKER.stroke_width(2)));
    }
    chart.configure_series_labels().position(legend).background_style(WHITE.mix(0.85)).border_style(BLACK.mix(0.3)).draw().map_err(render_err)?;
    Ok(())
}

/// SVG text of the figure for the scenario `name`; `c` is `None` when the walk had no steady
/// stride (the band is drawn alone and the title says so).
pub fn gait_cycle_svg(name: &str, c: Option<&GaitCycle>) -> Result<String, ExportError> {
    let band = normative();
    let strides = c.map_or("no steady stride".to_string(), |c| format!("{} steady strides", c.strides));
    let title = format!("{}: gait cycle, left leg, {strides}", crate::title::figure_title(name, "cpgwalk run"));
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (WIDTH, 3 * PANEL_H + 70)).into_drawing_area();
        root.fill(&WHITE).map_err(render_err)?;
        let (top, rest) = root.split_vertically(40);
        top.titled(&title, ("sans-serif", 18)).map_err(render_err)?;
        let (body, foot) = rest.split_vertically(3 * PANEL_H);
        foot.titled(&format!("band: {NORMATIVE_SOURCE}"), ("sans-serif", 12)).map_err(render_err)?;
        let p = body.split_evenly((3, 1));
        panel(&p[0], ("hip: thigh from the vertical, + flexion", SeriesLabelPosition::LowerLeft), &band.hip, c.map(|c| &c.hip), "")?;
        panel(&p[1], ("knee flexion", SeriesLabelPosition::UpperLeft), &band.knee, c.map(|c| &c.knee), "")?;
        panel(&p[2], ("ankle, + dorsiflexion", SeriesLabelPosition::LowerLeft), &band.ankle, c.and_then(|c| c.ankle.as_ref()), if c.is_some() { "point feet: no ankle" } else { "" })?;
        root.present().map_err(render_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cpgwalk::gait_cycle::PERCENTS;

    #[test]
    fn draws_the_band_and_the_curves() {
        let curve = |v: f64| Curve { mean: (0..PERCENTS).map(|i| v + i as f64 * 0.1).collect(), sd: vec![1.0; PERCENTS] };
        let c = GaitCycle { strides: 4, hip: curve(10.0), knee: curve(20.0), ankle: None };
        let svg = gait_cycle_svg("flat", Some(&c)).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("4 steady strides") && svg.contains("Schwartz"));
        assert!(svg.contains("point feet: no ankle"));
        assert!(svg.matches("<polygon").count() >= 5, "three bands and two walker spreads");
        let none = gait_cycle_svg("short", None).unwrap();
        assert!(none.contains("no steady stride") && none.matches("<polygon").count() >= 3);
    }
}
