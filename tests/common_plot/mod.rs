//! Helpers of the `plot_*` tests: small rub cases, running the binary, and
//! checks that a PNG or SVG is a real, non-blank picture.

#![allow(dead_code)]

use std::collections::HashSet;
use std::path::{Path, PathBuf};

#[path = "../common_generate/mod.rs"]
mod generate;
#[allow(unused_imports)] // each test file uses some of them
pub use generate::{rubgen, rubgen_ok, scratch};

/// The physics of the small rub case: the paper's rotor on its bearings
/// alone (`--rotor-beta-s 0`) with μ = 0.02, at 30 Hz (below its 48 Hz
/// critical speed) on the rigid ring with a 3 mm clearance, 2 s. Its linear
/// orbit (3.8 mm) exceeds the clearance, so the disk rubs in bounded full
/// annular contact; the rigid ring runs in a fraction of a second. The
/// machine is fixed here, not left to the defaults, so that the pictures'
/// checks (series sizes, labels) do not move with a recalibration.
pub const SMALL_RUN: [&str; 13] = [
    "--rotor-beta-s",
    "0",
    "--friction",
    "0.02",
    "--model",
    "rigid-ring",
    "--speed-hz",
    "30",
    "--clearance-m",
    "0.003",
    "--duration-s",
    "2",
    "--start=auto",
];

/// A small sweep of the same case: 25 (no rub), 30, 35 Hz (rub).
pub const SMALL_SWEEP: [&str; 17] = [
    "--rotor-beta-s",
    "0",
    "--friction",
    "0.02",
    "--model",
    "rigid-ring",
    "--clearance-m",
    "0.003",
    "--duration-s",
    "2",
    "--from-hz",
    "25",
    "--to-hz",
    "35",
    "--step-hz",
    "5",
    "--threads=1",
];

/// `rubgen simulate` of [`SMALL_RUN`] to `dir/run.parquet`.
pub fn simulate_small(dir: &Path) -> PathBuf {
    let out = dir.join("run.parquet");
    let mut args = vec!["simulate"];
    args.extend(SMALL_RUN);
    args.extend(["--out", out.to_str().unwrap()]);
    rubgen_ok(&args);
    out
}

/// `rubgen sweep` of [`SMALL_SWEEP`] to `dir/sweep.parquet` (+ companions).
pub fn sweep_small(dir: &Path) -> PathBuf {
    let out = dir.join("sweep.parquet");
    let mut args = vec!["sweep"];
    args.extend(SMALL_SWEEP);
    args.extend(["--out", out.to_str().unwrap()]);
    rubgen_ok(&args);
    out
}

/// The plots' series colours (`rubgen::plot::style`).
pub const BLUE: [u8; 3] = [31, 119, 180];
/// Casing / unbalance colour.
pub const ORANGE: [u8; 3] = [230, 120, 10];
/// Clearance / reverse whirl colour.
pub const RED: [u8; 3] = [214, 39, 40];

/// A decoded RGB picture.
pub struct Picture {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Row-major RGB pixels.
    pub pixels: Vec<[u8; 3]>,
}

impl Picture {
    /// Pixels that are not white.
    pub fn non_white(&self) -> usize {
        self.pixels
            .iter()
            .filter(|p| **p != [255, 255, 255])
            .count()
    }

    /// Distinct colours.
    pub fn colours(&self) -> usize {
        self.pixels.iter().collect::<HashSet<_>>().len()
    }

    /// Pixels of exactly `c`.
    pub fn count(&self, c: [u8; 3]) -> usize {
        self.pixels.iter().filter(|p| **p == c).count()
    }

    /// Dark pixels (text, black lines) in rows `rows`.
    pub fn dark_in_rows(&self, rows: std::ops::Range<u32>) -> usize {
        let w = self.width as usize;
        rows.flat_map(|r| self.pixels[r as usize * w..(r as usize + 1) * w].iter())
            .filter(|p| p.iter().all(|&v| v < 110))
            .count()
    }
}

/// Decode a PNG (8-bit RGB, as the plots write it).
pub fn decode_png(bytes: &[u8]) -> Picture {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("a PNG header");
    let mut buf = vec![0; reader.output_buffer_size().expect("a sane size")];
    let info = reader.next_frame(&mut buf).expect("PNG image data");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let pixels = buf[..info.buffer_size()]
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    Picture {
        width: info.width,
        height: info.height,
        pixels,
    }
}

/// A PNG of `width` × `height` that is not blank: at least 3 % of it drawn,
/// many colours (grid, series, anti-aliased text), at least `min_px`
/// pixels of each series colour in `series`, and text in the title rows.
pub fn check_png(bytes: &[u8], width: u32, height: u32, series: &[[u8; 3]], min_px: usize) {
    let p = decode_png(bytes);
    assert_eq!((p.width, p.height), (width, height));
    let area = (width * height) as usize;
    assert!(
        p.non_white() > area * 3 / 100,
        "{} drawn pixels",
        p.non_white()
    );
    assert!(p.colours() > 20, "{} colours", p.colours());
    for &c in series {
        assert!(p.count(c) >= min_px, "{c:?}: {} px", p.count(c));
    }
    // The title is the only thing in the top rows: glyphs there prove the
    // embedded font rendered.
    assert!(p.dark_in_rows(0..height / 25) > 100, "no title text");
}

/// The text contents of an SVG's `<text>` elements, XML entities decoded.
pub fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..];
            let raw = body[..body.find("</text>")?].trim();
            Some(
                raw.replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&quot;", "\"")
                    .replace("&amp;", "&"),
            )
        })
        .collect()
}

/// An SVG of `width` × `height` with balanced text elements, at least
/// `min_shapes` drawn shapes, a stroke in each series colour and every
/// label in `labels` among its texts.
pub fn check_svg(
    svg: &str,
    width: u32,
    height: u32,
    series: &[[u8; 3]],
    min_shapes: usize,
    labels: &[&str],
) {
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    assert!(svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains(&format!("width=\"{width}\" height=\"{height}\"")));
    assert_eq!(svg.matches("<text").count(), svg.matches("</text>").count());
    let shapes: usize = [
        "<polyline",
        "<path",
        "<circle",
        "<polygon",
        "<line",
        "<rect",
    ]
    .iter()
    .map(|t| svg.matches(t).count())
    .sum();
    assert!(shapes >= min_shapes, "{shapes} shapes");
    for c in series {
        let hex = format!("#{:02X}{:02X}{:02X}", c[0], c[1], c[2]);
        assert!(svg.contains(&hex), "no {hex} in the SVG");
    }
    let texts = svg_texts(svg);
    for label in labels {
        assert!(
            texts.iter().any(|t| t.contains(label)),
            "no text `{label}` among {texts:?}"
        );
    }
}

/// Names of the entries of `dir`.
pub fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|r| {
            r.flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}
