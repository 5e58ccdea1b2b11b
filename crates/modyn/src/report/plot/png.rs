//! PNG copies of the plots: the SVG text that [`super::render_svg`] produces is rasterised, so
//! the SVG and the PNG of a figure show exactly the same drawing.
//!
//! The one dependency is `resvg` (which brings the `usvg` SVG parser and the `tiny-skia`
//! rasteriser), with its default features off and only `text` (text layout), `system-fonts`
//! (find the installed fonts) and `memmap-fonts` (map font files rather than read them) on:
//! its other feature, `raster-images`, decodes embedded bitmaps, which plots never contain. PNG
//! encoding is tiny-skia's `png-format` feature, which resvg always enables (it depends on
//! tiny-skia with its default features), so tiny-skia need not be named here.
//!
//! The SVG leaves fonts to its viewer; here the system's fonts are loaded once per process and
//! the generic family `sans-serif` that the SVG asks for is mapped to an installed font. With no
//! font at all the PNG is still made, without its text, and [`png_font_warning`] says so.

use std::sync::{Arc, OnceLock};

use resvg::tiny_skia;
use resvg::usvg::{self, fontdb};

use super::PlotError;

/// Largest image made, in pixels (4 bytes each while drawing, so 400 MB).
const MAX_PNG_PIXELS: u64 = 100_000_000;

/// Families tried in this order for `sans-serif` when the one the system configuration names
/// (or fontdb's default, Arial) is not installed. DejaVu Sans comes first: the SVG layout's
/// estimate of text widths is made for it.
const SANS_SERIF_FAMILIES: [&str; 6] =
    ["DejaVu Sans", "Liberation Sans", "Arial", "Helvetica", "Noto Sans", "FreeSans"];

/// What [`png_font_warning`] says when no font was found.
const NO_FONT_WARNING: &str =
    "no system font was found, so the PNG plots have no text (titles, labels, ticks); the SVG plots are complete";

/// Rasterises an SVG document (as from [`super::render_svg`]) at one PNG pixel per SVG pixel,
/// on a white background, and returns the PNG file's bytes. Text is drawn with the system's
/// fonts, loaded on the first call; without any font the image has no text
/// ([`png_font_warning`]).
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, PlotError> {
    rasterize(svg, system_fonts())
}

/// `Some(warning)` if the PNG plots come out without text because no system font was found;
/// `None` when text is drawn. Loads the system fonts if that has not happened yet.
pub fn png_font_warning() -> Option<&'static str> {
    system_fonts().is_empty().then_some(NO_FONT_WARNING)
}

/// The system's fonts, loaded on first use and kept for the rest of the process.
fn system_fonts() -> &'static Arc<fontdb::Database> {
    static FONTS: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    FONTS.get_or_init(|| Arc::new(load_system_fonts()))
}

/// Loads the installed fonts and makes `sans-serif` name one of them (if there is any).
fn load_system_fonts() -> fontdb::Database {
    let mut db = fontdb::Database::new();
    db.load_system_fonts();
    if let Some(family) = sans_serif_replacement(&db) {
        db.set_sans_serif_family(family);
    }
    db
}

/// The family to use for `sans-serif` if the current one is not installed: the first installed
/// of [`SANS_SERIF_FAMILIES`], else the first family of any installed font; `None` if the
/// current one is fine or there are no fonts.
fn sans_serif_replacement(db: &fontdb::Database) -> Option<String> {
    let installed = |name: &str| db.faces().any(|face| face.families.iter().any(|(family, _)| family == name));
    if installed(db.family_name(&fontdb::Family::SansSerif)) {
        return None;
    }
    SANS_SERIF_FAMILIES
        .iter()
        .find(|name| installed(name))
        .map(|name| (*name).to_owned())
        .or_else(|| db.faces().find_map(|face| face.families.first().map(|(family, _)| family.clone())))
}

/// [`svg_to_png`] with the fonts `fonts`.
fn rasterize(svg: &str, fonts: &Arc<fontdb::Database>) -> Result<Vec<u8>, PlotError> {
    let failed = |why: String| PlotError::Rasterize(why);
    let options = usvg::Options { fontdb: Arc::clone(fonts), ..usvg::Options::default() };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| failed(format!("the SVG does not parse: {e}")))?;
    let size = tree.size().to_int_size();
    let (width_px, height_px) = (size.width(), size.height());
    if u64::from(width_px) * u64::from(height_px) > MAX_PNG_PIXELS {
        return Err(failed(format!("{width_px}x{height_px} px is more than the {MAX_PNG_PIXELS} pixels allowed")));
    }
    let mut pixmap = tiny_skia::Pixmap::new(width_px, height_px)
        .ok_or_else(|| failed(format!("no {width_px}x{height_px} px image could be made")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(&tree, tiny_skia::Transform::identity(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| failed(format!("encoding the PNG: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decoded PNG: width, height and RGBA pixels (tiny-skia's premultiplied RGBA, which is
    /// plain RGBA for the opaque images made here).
    fn decode(png: &[u8]) -> tiny_skia::Pixmap {
        tiny_skia::Pixmap::decode_png(png).expect("a valid PNG")
    }

    const SVG: &str = r##"<svg width="60" height="40" viewBox="0 0 60 40" xmlns="http://www.w3.org/2000/svg">
<rect x="0" y="0" width="60" height="40" fill="#FFFFFF"/>
<line x1="10" y1="20" x2="50" y2="20" stroke="#000000" stroke-width="2"/>
<text x="30" y="10" font-family="sans-serif" font-size="12">Hi</text>
</svg>"##;

    #[test]
    fn rasterises_at_the_svg_size_on_white() {
        let png = svg_to_png(SVG).unwrap();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"));
        let image = decode(&png);
        assert_eq!((image.width(), image.height()), (60, 40));
        let corner = image.pixel(0, 39).unwrap();
        assert_eq!((corner.red(), corner.green(), corner.blue(), corner.alpha()), (255, 255, 255, 255));
        let line = image.pixel(30, 20).unwrap();
        assert!(line.red() < 50, "{line:?}");
    }

    #[test]
    fn without_fonts_the_png_is_still_made_without_text() {
        let no_fonts = Arc::new(fontdb::Database::new());
        let image = decode(&rasterize(SVG, &no_fonts).unwrap());
        assert!(image.pixel(30, 20).unwrap().red() < 50, "the line is drawn");
        assert!(image.pixels()[..60 * 12].iter().all(|p| p.red() == 255), "no text without fonts");
    }

    #[test]
    fn sans_serif_names_an_installed_font() {
        let db = system_fonts();
        if db.is_empty() {
            println!("note: no system font found; skipping the font check");
            return;
        }
        assert!(png_font_warning().is_none());
        let query = fontdb::Query { families: &[fontdb::Family::SansSerif], ..fontdb::Query::default() };
        assert!(db.query(&query).is_some(), "sans-serif is {}", db.family_name(&fontdb::Family::SansSerif));
    }

    #[test]
    fn bad_svg_is_a_rasterize_error() {
        let e = svg_to_png("<svg").unwrap_err();
        assert!(matches!(e, PlotError::Rasterize(_)));
        assert!(e.to_string().contains("PNG"), "{e}");
    }
}
