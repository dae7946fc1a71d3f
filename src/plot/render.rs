//! From a figure to the bytes of a PNG or SVG file, and to the file itself
//! (written under a temporary name and renamed when complete, so a failed
//! plot leaves nothing behind).

use super::png_text::GlyphBitmap;
use super::{PlotError, font};
use crate::io::{AtomicFile, IoError};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::io::Write;
use std::path::Path;

/// Picture file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Portable Network Graphics (RGB, 8 bit).
    Png,
    /// Scalable Vector Graphics.
    Svg,
}

impl Format {
    /// The format named by the extension of `path` (`.png` or `.svg`, any case).
    pub fn from_path(path: &Path) -> Result<Format, PlotError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("png") => Ok(Format::Png),
            Some("svg") => Ok(Format::Svg),
            _ => Err(PlotError::UnknownFormat {
                path: path.display().to_string(),
            }),
        }
    }
}

/// Picture size in pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Size {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
}

/// Smallest and largest accepted side, px.
pub const SIDE_RANGE_PX: (u32, u32) = (200, 4000);

impl Size {
    /// The gallery's and the CLI's default, 800 × 600.
    pub const DEFAULT: Size = Size {
        width: 800,
        height: 600,
    };

    /// Check both sides against [`SIDE_RANGE_PX`].
    pub fn validate(self) -> Result<Size, PlotError> {
        let (lo, hi) = SIDE_RANGE_PX;
        for (name, v) in [("width", self.width), ("height", self.height)] {
            if !(lo..=hi).contains(&v) {
                return Err(PlotError::InvalidOption {
                    name: name.into(),
                    value: v.to_string(),
                    allowed: format!("{lo}..={hi} pixels"),
                });
            }
        }
        Ok(self)
    }
}

/// Something that can draw itself on any plotters backend.
pub trait Figure {
    /// Draw onto `root` (already cleared to white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError>;
}

/// The picture as the bytes of a file of `format`.
pub fn render<F: Figure>(figure: &F, format: Format, size: Size) -> Result<Vec<u8>, PlotError> {
    let size = size.validate()?;
    // Both backends lay text out with the font's metrics (the SVG backend
    // to place and anchor its <text> elements), so both need it registered.
    font::ensure_registered()?;
    let dims = (size.width, size.height);
    match format {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, dims).into_drawing_area();
                root.fill(&WHITE)?;
                figure.draw(&root)?;
                root.present()?;
            }
            Ok(svg.into_bytes())
        }
        Format::Png => {
            let mut rgb = vec![0u8; 3 * size.width as usize * size.height as usize];
            {
                let bitmap = BitMapBackend::with_buffer(&mut rgb, dims);
                let root = GlyphBitmap::new(bitmap)
                    .ok_or_else(|| {
                        PlotError::Draw("the embedded DejaVu Sans font could not be parsed".into())
                    })?
                    .into_drawing_area();
                root.fill(&WHITE)?;
                figure.draw(&root)?;
                root.present()?;
            }
            encode_png(&rgb, size)
        }
    }
}

/// Encode an RGB buffer as PNG.
fn encode_png(rgb: &[u8], size: Size) -> Result<Vec<u8>, PlotError> {
    let mut out = Vec::new();
    let encode = |e: png::EncodingError| PlotError::Encode(e.to_string());
    {
        let mut encoder = png::Encoder::new(&mut out, size.width, size.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(encode)?;
        writer.write_image_data(rgb).map_err(encode)?;
        writer.finish().map_err(encode)?;
    }
    Ok(out)
}

/// Render `figure` and write it to `path` (format from the extension)
/// atomically: the file appears only once complete.
pub fn write_figure<F: Figure>(figure: &F, path: &Path, size: Size) -> Result<(), PlotError> {
    let format = Format::from_path(path)?;
    let bytes = render(figure, format, size)?;
    let (atomic, mut file) = AtomicFile::create(path)?;
    file.write_all(&bytes)
        .and_then(|()| file.sync_all())
        .map_err(|e| IoError::File {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
    drop(file);
    atomic.commit()?;
    Ok(())
}
