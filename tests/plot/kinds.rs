//! Every plot kind draws a real picture, as PNG and as SVG, from the files
//! of a small `rubgen simulate` and `rubgen sweep` (rigid ring, rubbing):
//! the PNG decodes with the requested size, is far from blank and carries
//! its series colours and title text; the SVG is well formed and holds the
//! series strokes and the axis labels with their units.

use crate::common_plot;

use common_plot::{
    BLUE, ORANGE, RED, check_png, check_svg, scratch, simulate_small, svg_texts, sweep_small,
};
use rubgen::plot::{
    AmplitudeSpectrum, Bifurcation, CampbellPlot, Channel, Figure, ForceHistory, Format,
    FullSpectrumPlot, Orbit, PlotSource, PolarAmplitude, RunData, Size, SweepData, TimeTrace,
    Waterfall, render,
};
use std::path::PathBuf;
use std::sync::OnceLock;

/// Not the default size, so that honouring the size is checked.
const SIZE: Size = Size {
    width: 640,
    height: 480,
};

struct Inputs {
    run: RunData,
    sweep: SweepData,
}

fn inputs() -> &'static Inputs {
    static INPUTS: OnceLock<Inputs> = OnceLock::new();
    INPUTS.get_or_init(|| {
        let d: PathBuf = scratch("kinds");
        let run = match PlotSource::open(&simulate_small(&d)).unwrap() {
            PlotSource::Run(r) => *r,
            PlotSource::Sweep(_) => panic!("a simulate output read as a sweep"),
        };
        let sweep = match PlotSource::open(&sweep_small(&d)).unwrap() {
            PlotSource::Sweep(s) => *s,
            PlotSource::Run(_) => panic!("a sweep output read as a run"),
        };
        let _ = std::fs::remove_dir_all(&d);
        Inputs { run, sweep }
    })
}

/// Render `fig` both ways and check both.
fn check<F: Figure>(fig: &F, series: &[[u8; 3]], min_px: usize, labels: &[&str]) -> String {
    let png = render(fig, Format::Png, SIZE).unwrap();
    check_png(&png, SIZE.width, SIZE.height, series, min_px);
    let svg = String::from_utf8(render(fig, Format::Svg, SIZE).unwrap()).unwrap();
    check_svg(&svg, SIZE.width, SIZE.height, series, 20, labels);
    svg
}

#[test]
fn small_case_rubs_so_the_pictures_show_contact() {
    let l = &inputs().run.labels;
    assert_eq!(l.regime, "full_annular_rub");
    assert!(l.contact_fraction > 0.99);
}

#[test]
fn orbit_shows_the_orbit_and_the_clearance_circle() {
    let run = &inputs().run;
    let svg = check(
        &Orbit {
            run,
            revolutions: None,
        },
        &[BLUE, RED],
        300,
        &[
            "Disk x (mm)",
            "Disk y (mm)",
            "clearance 3.0 mm",
            "Disk orbit — 30 Hz",
        ],
    );
    // Concentric casing: no casing-centre marker.
    assert!(!svg_texts(&svg).iter().any(|t| t.contains("casing centre")));
}

#[test]
fn time_trace_shows_x_and_y_of_either_channel() {
    let run = &inputs().run;
    for (channel, name) in [
        (Channel::Rotor, "disk centre"),
        (Channel::Casing, "rigid ring"),
    ] {
        check(
            &TimeTrace {
                run,
                channel,
                revolutions: Some(5),
            },
            &[BLUE, ORANGE],
            200,
            &["Time (s)", "Displacement (", name],
        );
    }
}

#[test]
fn spectrum_labels_the_synchronous_peak() {
    let run = &inputs().run;
    check(
        &AmplitudeSpectrum {
            run,
            channel: Channel::Rotor,
            max_freq_hz: None,
            decibel: false,
        },
        &[BLUE],
        200,
        &["Frequency (Hz)", "Amplitude (mm)", "1X", "Rotor spectrum"],
    );
    // In dB the weak asynchronous component of the rubbing run (75.9 Hz,
    // below 1 % of 1X and so unlabelled on the linear axis) is labelled too.
    let svg = check(
        &AmplitudeSpectrum {
            run,
            channel: Channel::Rotor,
            max_freq_hz: None,
            decibel: true,
        },
        &[BLUE],
        200,
        &["Amplitude (dB re ", "1X", "Rotor spectrum"],
    );
    assert!(
        svg_texts(&svg)
            .iter()
            .any(|t| t.ends_with("X)") && t.contains(" Hz ("))
    );
    check(
        &AmplitudeSpectrum {
            run,
            channel: Channel::Casing,
            max_freq_hz: Some(100.0),
            decibel: false,
        },
        &[ORANGE],
        200,
        &["Frequency (Hz)", "Amplitude (", "1X", "Casing spectrum"],
    );
}

#[test]
fn full_spectrum_shows_forward_whirl_at_plus_1x() {
    let run = &inputs().run;
    check(
        &FullSpectrumPlot {
            run,
            channel: Channel::Rotor,
            max_freq_hz: None,
        },
        &[BLUE, RED],
        100,
        &[
            "Frequency (Hz): reverse < 0 < forward",
            "Amplitude (mm)",
            "+1X",
        ],
    );
}

#[test]
fn forces_compare_rub_and_unbalance_force() {
    let run = &inputs().run;
    check(
        &ForceHistory {
            run,
            revolutions: None,
        },
        &[BLUE, ORANGE],
        300,
        &[
            "Force magnitude (N)",
            "unbalance force |U Ω²|",
            "rub force |F_rub|",
        ],
    );
}

#[test]
fn polar_draws_one_colour_per_revolution_on_a_polar_grid() {
    let run = &inputs().run;
    // The small case is steady, so its revolutions overlap and each later
    // one hides the one before: one revolution shows the curve's size (a
    // circle of ≈ 3.15 mm on the 3–3.2 mm scale), three their colours.
    let one = PolarAmplitude {
        run,
        revolutions: Some(1),
    };
    let png = render(&one, Format::Png, SIZE).unwrap();
    check_png(&png, SIZE.width, SIZE.height, &[BLUE], 200);
    check(
        &PolarAmplitude {
            run,
            revolutions: Some(3),
        },
        &[BLUE, ORANGE],
        20,
        &["90°", "180°", " mm", "revolution 3"],
    );
}

#[test]
fn bifurcation_shows_each_speed_and_the_clearance() {
    let sweep = &inputs().sweep;
    assert_eq!(sweep.speeds.len(), 3);
    check(
        &Bifurcation { sweep },
        &[BLUE, ORANGE, RED],
        20,
        &[
            "Spin speed (Hz)",
            "Disk radius once per revolution (mm)",
            "radial clearance 3.0 mm",
            "no_rub",
            "full_annular_rub",
        ],
    );
}

#[test]
fn waterfall_cascades_the_spectra_of_every_speed() {
    let sweep = &inputs().sweep;
    let spectra = sweep.spectra.as_ref().expect("the sweep wrote spectra");
    assert_eq!(spectra.len(), 3);
    for (channel, color) in [(Channel::Rotor, BLUE), (Channel::Casing, ORANGE)] {
        check(
            &Waterfall {
                sweep,
                channel,
                max_freq_hz: None,
            },
            &[color],
            300,
            &["Frequency (Hz)", "Spin speed (Hz)", "1X", "2X"],
        );
    }
}

#[test]
fn campbell_marks_the_critical_speeds() {
    let rotor = rubgen::model::rotor::Rotor::paper_default();
    let speeds: Vec<f64> = (0..=40).map(|i| 5.0 * i as f64).collect();
    let fig = CampbellPlot {
        diagram: rubgen::solve::campbell(&rotor, &speeds, 3).unwrap(),
        critical: rubgen::solve::critical_speeds(&rotor, 200.0, 201).unwrap(),
        rotor_label: "default rotor".into(),
    };
    let svg = check(
        &fig,
        &[BLUE, RED],
        300,
        &[
            "Spin speed (Hz)",
            "Natural frequency (Hz)",
            "F1",
            "B1",
            "1X",
        ],
    );
    // The labelled forward critical speeds are the paper's 48.1 and
    // 151.9 Hz within the 0.5 % of the rotor validation.
    let labelled: Vec<f64> = svg_texts(&svg)
        .iter()
        .filter_map(|t| t.strip_suffix(" Hz")?.parse().ok())
        .collect();
    for paper in [48.1, 151.9] {
        assert!(
            labelled.iter().any(|f| (f - paper).abs() < 0.005 * paper),
            "{paper} Hz not among {labelled:?}"
        );
    }
}

#[test]
fn a_size_outside_the_range_is_refused() {
    let run = &inputs().run;
    let fig = Orbit {
        run,
        revolutions: None,
    };
    for size in [(100, 600), (800, 5000)] {
        let err = render(
            &fig,
            Format::Png,
            Size {
                width: size.0,
                height: size.1,
            },
        )
        .unwrap_err();
        assert!(err.is_invalid_input(), "{err}");
    }
}
