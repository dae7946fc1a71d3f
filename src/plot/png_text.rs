//! The bitmap backend with PNG text drawn right.
//!
//! plotters 0.3.7 draws `ab_glyph` text without each glyph's left side
//! bearing: every glyph sits at its advance origin instead of its outline's
//! left edge, so in PNG pictures "clearance" read "dearance" and "10.0"
//! read "1 0.0" (SVG was right: there the viewer lays the text out).
//! [`GlyphBitmap`] forwards everything to plotters' `BitMapBackend` except
//! text, which it rasterises with `ab_glyph` itself: the same font (the
//! embedded DejaVu Sans), size, anchor, rotation and layout box as plotters,
//! and each glyph at its origin plus its bearing.

use super::font::DEJAVU_SANS;
use ab_glyph::{Font, FontRef, ScaleFont};
use plotters::prelude::BitMapBackend;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

/// `BitMapBackend` with correct glyph placement.
pub struct GlyphBitmap<'a> {
    inner: BitMapBackend<'a>,
    font: FontRef<'static>,
}

impl<'a> GlyphBitmap<'a> {
    /// Wraps `inner`; fails only if the embedded font cannot be parsed.
    pub fn new(inner: BitMapBackend<'a>) -> Option<Self> {
        let font = FontRef::try_from_slice(DEJAVU_SANS).ok()?;
        Some(GlyphBitmap { inner, font })
    }

    /// Every covered pixel of `text` at `size` px with its coverage, the
    /// glyph origins laid out as plotters does (advance plus kerning, the
    /// baseline `size / 2` below the top), each outline at its own bounds.
    fn coverage(&self, text: &str, size: f32, mut put: impl FnMut(i32, i32, f32)) {
        let font = self.font.as_scaled(size);
        let mut x_origin = 0f32;
        let mut prev = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                x_origin += font.kern(p, id);
            }
            prev = Some(id);
            if let Some(outline) = font.outline_glyph(font.scaled_glyph(c)) {
                let bounds = outline.px_bounds();
                let x0 = (x_origin + bounds.min.x) as i32;
                let y0 = (size / 2.0 + bounds.min.y) as i32;
                outline.draw(|gx, gy, cover| put(x0 + gx as i32, y0 + gy as i32, cover));
            }
            x_origin += font.h_advance(id);
        }
    }
}

type Error<'a> = DrawingErrorKind<<BitMapBackend<'a> as DrawingBackend>::ErrorType>;

impl<'a> DrawingBackend for GlyphBitmap<'a> {
    type ErrorType = <BitMapBackend<'a> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Error<'a>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), Error<'a>> {
        self.inner.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Error<'a>> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Error<'a>> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Error<'a>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Error<'a>> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Error<'a>> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Error<'a>> {
        self.inner.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), Error<'a>> {
        self.inner.blit_bitmap(pos, size, src)
    }

    /// Text as plotters' default `draw_text` places it (layout box, anchor,
    /// rotation), with the glyphs from [`GlyphBitmap::coverage`].
    fn draw_text<T: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: BackendCoord,
    ) -> Result<(), Error<'a>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let ((min_x, min_y), (max_x, max_y)) = style
            .layout_box(text)
            .map_err(|e| DrawingErrorKind::FontError(Box::new(e)))?;
        let (width, height) = (max_x - min_x, max_y - min_y);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0,
            HPos::Right => -width,
            HPos::Center => -width / 2,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -height / 2,
            VPos::Bottom => -height,
        };
        let transform = style.transform();
        let (w, h) = self.get_size();
        let mut pixels = Vec::new();
        self.coverage(text, style.size() as f32, |x, y, cover| {
            let (x, y) = transform.transform(x + dx - min_x, y + dy - min_y);
            let (x, y) = (pos.0 + x, pos.1 + y);
            if x >= 0 && x < w as i32 && y >= 0 && y < h as i32 {
                pixels.push(((x, y), cover));
            }
        });
        for (p, cover) in pixels {
            let c = BackendColor {
                alpha: color.alpha * f64::from(cover),
                rgb: color.rgb,
            };
            self.inner.draw_pixel(p, c)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use plotters::prelude::*;

    /// Columns of `buf` (RGB, `w` wide) with any dark pixel, as runs of
    /// consecutive inked columns: (first, last).
    fn ink_runs(buf: &[u8], w: usize) -> Vec<(usize, usize)> {
        let h = buf.len() / (3 * w);
        let inked: Vec<bool> = (0..w)
            .map(|x| (0..h).any(|y| buf[3 * (y * w + x)] < 128))
            .collect();
        let mut runs = Vec::new();
        let mut start = None;
        for (x, &ink) in inked.iter().chain([&false]).enumerate() {
            match (ink, start) {
                (true, None) => start = Some(x),
                (false, Some(s)) => {
                    runs.push((s, x - 1));
                    start = None;
                }
                _ => {}
            }
        }
        runs
    }

    fn render(text: &str) -> Vec<(usize, usize)> {
        let (w, h) = (240usize, 80usize);
        let mut buf = vec![255u8; 3 * w * h];
        {
            let bitmap = BitMapBackend::with_buffer(&mut buf, (w as u32, h as u32));
            let root = GlyphBitmap::new(bitmap).unwrap().into_drawing_area();
            super::super::font::ensure_registered().unwrap();
            let style = TextStyle::from((super::super::font::FAMILY, 48.0).into_font());
            root.draw_text(text, &style, (10, 10)).unwrap();
            root.present().unwrap();
        }
        ink_runs(&buf, w)
    }

    /// "cl" is two glyphs with white between them (DejaVu Sans: the right
    /// bearing of c plus the left bearing of l is about 0.15 em, 7 px at
    /// 48 px), where plotters' own ab_glyph text joins them into a "d".
    /// "1" and "0" are not set apart: the white between them is no wider
    /// than between "0" and "0" (both about 0.2 em).
    #[test]
    fn glyphs_sit_at_their_bearings() {
        let cl = render("cl");
        assert_eq!(cl.len(), 2, "{cl:?}");
        assert!(cl[1].0 - cl[0].1 >= 4, "{cl:?}");
        let ten = render("100");
        assert_eq!(ten.len(), 3, "{ten:?}");
        let gap_10 = ten[1].0 - ten[0].1;
        let gap_00 = ten[2].0 - ten[1].1;
        assert!(
            gap_10 <= gap_00 + 2,
            "1-0 gap {gap_10} px vs 0-0 {gap_00} px"
        );
    }
}
