//! The convergence figure of a tuning run: the best cost so far and each generation's best
//! against the number of scenario runs.

use crate::ExportError;
use plotters::prelude::*;

fn render_err(e: impl std::fmt::Display) -> ExportError {
    ExportError::Render { what: "convergence.svg", message: e.to_string() }
}

/// SVG text of the figure. `points` are `(runs so far, best cost so far, this generation's best
/// cost)`; `title` is drawn on top (cut to 120 characters).
pub fn convergence(title: &str, points: &[(f64, f64, f64)]) -> Result<String, ExportError> {
    let finite = points.iter().flat_map(|p| [p.1, p.2]).filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
    let pad = 0.06 * (hi - lo).max(1e-6);
    let x_max = points.iter().map(|p| p.0).fold(1.0, f64::max);
    let title: String = title.chars().take(120).collect();
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, (800, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(render_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(0.0..x_max, (lo - pad)..(hi + pad))
            .map_err(render_err)?;
        chart.configure_mesh().x_desc("scenario runs").y_desc("cost (sum of goal penalties)").light_line_style(RGBColor(235, 235, 235)).draw().map_err(render_err)?;
        let gen = RGBColor(150, 150, 150);
        chart
            .draw_series(points.iter().filter(|p| p.2.is_finite()).map(|p| Circle::new((p.0, p.2), 3, gen.filled())))
            .map_err(render_err)?
            .label("best of the generation")
            .legend(move |(x, y)| Circle::new((x + 9, y), 3, gen.filled()));
        let best = RGBColor(31, 90, 180);
        chart
            .draw_series(LineSeries::new(points.iter().filter(|p| p.1.is_finite()).map(|p| (p.0, p.1)), best.stroke_width(2)))
            .map_err(render_err)?
            .label("best so far")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], best.stroke_width(2)));
        chart.configure_series_labels().position(SeriesLabelPosition::UpperRight).background_style(WHITE.mix(0.85)).border_style(BLACK.mix(0.3)).draw().map_err(render_err)?;
        root.present().map_err(render_err)?;
    }
    Ok(buf)
}

#[cfg(test)]
mod tests {
    #[test]
    fn draws_both_series_and_the_axes() {
        let pts: Vec<(f64, f64, f64)> = (1..20).map(|g| (6.0 * g as f64, 10.0 / g as f64, 12.0 / g as f64)).collect();
        let svg = super::convergence("tune fig12", &pts).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("scenario runs") && svg.contains("best so far"));
        assert!(svg.matches("<circle").count() >= 19, "one dot per generation");
    }
}
