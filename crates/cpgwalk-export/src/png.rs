//! PNG rendering of our SVG figures (resvg, with the system's fonts for the labels).

use crate::ExportError;
use resvg::{tiny_skia, usvg};

/// Rasterises SVG text to PNG bytes at `scale` pixels per SVG unit.
pub fn from_svg(svg: &str, scale: f32) -> Result<Vec<u8>, ExportError> {
    let err = |m: String| ExportError::Render { what: "PNG", message: m };
    let mut opt = usvg::Options::default();
    let db = opt.fontdb_mut();
    db.load_system_fonts();
    // The SVGs ask for the generic "sans-serif"; map it to a font that is there.
    if let Some(family) = ["DejaVu Sans", "Liberation Sans", "Noto Sans", "Arial"]
        .iter()
        .find(|f| db.faces().any(|face| face.families.iter().any(|(n, _)| n == *f)))
    {
        db.set_sans_serif_family(*family);
    }
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| err(e.to_string()))?;
    let size = tree.size().to_int_size().scale_by(scale).ok_or_else(|| err("empty figure".into()))?;
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).ok_or_else(|| err("figure too large".into()))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::from_scale(scale, scale), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| err(e.to_string()))
}
