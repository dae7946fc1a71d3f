//! Pictures of runs, sweeps and the rotor's modes, as PNG or SVG
//! (`rubgen plot`), drawn with plotters.
//!
//! Data ([`PlotSource`]): one run ([`RunData`], from the solver or a
//! `rubgen simulate --out` file) or a sweep ([`SweepData`], from the files
//! of `rubgen sweep --out`); the Campbell diagram comes from the rotor.
//! Each kind of picture is one [`Figure`]:
//!
//! | figure | from | shows |
//! |---|---|---|
//! | [`Orbit`] | run | disk orbit with the clearance circle / eccentric casing profile |
//! | [`TimeTrace`] | run | x and y displacement against time |
//! | [`AmplitudeSpectrum`] | run | y amplitude spectrum, 1X/2X/asynchronous peaks labelled |
//! | [`FullSpectrumPlot`] | run | full spectrum, forward and reverse whirl |
//! | [`ForceHistory`] | run | rub force against unbalance force |
//! | [`PolarAmplitude`] | run | disk radius in polar coordinates, angle = time |
//! | [`Bifurcation`] | sweep | once-per-revolution radius against speed |
//! | [`Waterfall`] | sweep | cascade of spectra over speed |
//! | [`CampbellPlot`] | rotor | Campbell diagram with the critical speeds |
//!
//! [`write_figure`] renders one to a file, the format chosen by the
//! extension; PNG text uses the embedded DejaVu Sans font, so no system
//! font is needed.
//!
//! ## Example
//!
//! ```
//! use rubgen::model::rotor::Rotor;
//! use rubgen::plot::{CampbellPlot, Format, Size, render};
//! use rubgen::solve::{campbell, critical_speeds};
//!
//! let rotor = Rotor::paper_default();
//! let speeds: Vec<f64> = (0..=20).map(|i| 10.0 * i as f64).collect();
//! let plot = CampbellPlot {
//!     diagram: campbell(&rotor, &speeds, 2).unwrap(),
//!     critical: critical_speeds(&rotor, 200.0, 201).unwrap(),
//!     rotor_label: "default rotor".into(),
//! };
//! let svg = render(&plot, Format::Svg, Size::DEFAULT).unwrap();
//! assert!(String::from_utf8(svg).unwrap().contains("Spin speed (Hz)"));
//! ```

pub mod bifurcation;
pub mod campbell;
mod error;
mod font;
pub mod forces;
pub mod full_spectrum;
pub mod orbit;
pub mod peak_labels;
mod png_text;
pub mod polar;
mod render;
pub mod run_data;
mod source;
pub mod spectrum;
pub mod style;
pub mod sweep_data;
pub mod time_trace;
pub mod waterfall;

pub use bifurcation::Bifurcation;
pub use campbell::CampbellPlot;
pub use error::PlotError;
pub use forces::ForceHistory;
pub use full_spectrum::FullSpectrumPlot;
pub use orbit::Orbit;
pub use polar::PolarAmplitude;
pub use render::{Figure, Format, SIDE_RANGE_PX, Size, render, write_figure};
pub use run_data::{Channel, RunData, RunLabels};
pub use source::PlotSource;
pub use spectrum::AmplitudeSpectrum;
pub use sweep_data::SweepData;
pub use time_trace::TimeTrace;
pub use waterfall::Waterfall;
