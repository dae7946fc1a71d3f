//! The one font of every picture: DejaVu Sans, embedded in the binary
//! (`assets/fonts/`, Bitstream Vera licence beside it) and registered with
//! plotters' `ab_glyph` text backend, so PNG text needs no system font.
//! SVG output is laid out with the same metrics, names the family and
//! leaves the glyphs to the viewer.

use super::PlotError;
use std::sync::OnceLock;

/// The family name the pictures use.
pub const FAMILY: &str = "sans-serif";

pub(super) static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Register the embedded font (once per process; later calls are free).
pub fn ensure_registered() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FAMILY, plotters::style::FontStyle::Normal, DEJAVU_SANS)
            .is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Draw(
            "the embedded DejaVu Sans font could not be parsed".into(),
        ))
    }
}
