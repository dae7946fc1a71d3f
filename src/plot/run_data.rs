//! One simulated run as the plots of a run read it: the time histories,
//! the analysis window, the speed, the clearance geometry and the labels,
//! either straight from the solver or from a `rubgen simulate --out` file.

use super::PlotError;
use crate::io::Table;
use crate::pipeline::RunSummary;
use crate::solve::rub::{History, RubRun, RubScenario, Stator};
use serde_json::Value;
use std::ops::Range;

/// Ground-truth labels shown beside the pictures.
#[derive(Debug, Clone, PartialEq)]
pub struct RunLabels {
    /// Regime (`no_rub`, `partial_rub`, `full_annular_rub`, `rub_dominated`).
    pub regime: String,
    /// Periodicity label (`period-n`, `quasi-periodic`, `irregular`).
    pub periodicity: String,
    /// Whirl direction (`forward`, `backward`, `mixed`).
    pub whirl: String,
    /// Share of the window's samples in contact.
    pub contact_fraction: f64,
    /// Mean rub force over the unbalance force.
    pub rub_to_unbalance_force_ratio: f64,
}

/// A run ready to plot.
#[derive(Debug, Clone)]
pub struct RunData {
    /// Every recorded step (the transient included).
    pub history: History,
    /// First sample of the analysis (steady-state) window.
    pub window_start: usize,
    /// Spin speed, Hz.
    pub speed_hz: f64,
    /// Sample rate of the histories, Hz.
    pub sample_rate_hz: f64,
    /// Radial clearance between disk rim and stator, m.
    pub clearance_m: f64,
    /// Casing centre relative to the bearing axis, m.
    pub casing_centre_m: [f64; 2],
    /// Stator model (`flexible` or `rigid-ring`).
    pub model: String,
    /// Ground truth of the window.
    pub labels: RunLabels,
    /// Where the run came from (a file path, or `simulation`), for messages.
    pub source: String,
}

impl RunData {
    /// From a run of the solver and its scenario; `model` is the stator
    /// label (`flexible` or `rigid-ring`).
    pub fn from_run(run: &RubRun, scenario: &RubScenario) -> RunData {
        let summary = RunSummary::of(run, scenario.integration.dt_s);
        let (model, geometry) = match &scenario.stator {
            Stator::RigidRing(r) => ("rigid-ring", r.geometry),
            Stator::FlexibleCasing(c) => ("flexible", c.geometry),
        };
        let t = &summary.truth;
        RunData {
            history: run.history.clone(),
            window_start: run.window_start,
            speed_hz: scenario.speed_hz,
            sample_rate_hz: summary.sample_rate_hz,
            clearance_m: scenario.min_gap_m() + geometry.eccentricity_m,
            casing_centre_m: geometry.centre_m(),
            model: model.into(),
            labels: RunLabels {
                regime: t.regime.as_str().into(),
                periodicity: summary.periodicity_label.clone(),
                whirl: json_str(&serde_json::to_value(t.whirl_direction).unwrap_or_default()),
                contact_fraction: t.contact_fraction,
                rub_to_unbalance_force_ratio: t.rub_to_unbalance_force_ratio,
            },
            source: "simulation".into(),
        }
    }

    /// From the table of a `rubgen simulate --out` file (its footer holds
    /// `rubgen.parameters` and `rubgen.summary`).
    pub fn from_table(table: &Table) -> Result<RunData, PlotError> {
        let path = table.path().display().to_string();
        let json = |key: &str| -> Result<Value, PlotError> {
            let raw = table
                .metadata
                .get(key)
                .ok_or_else(|| PlotError::NotRubgenOutput {
                    path: path.clone(),
                    reason: format!("its footer has no `{key}`"),
                })?;
            serde_json::from_str(raw).map_err(|e| PlotError::NotRubgenOutput {
                path: path.clone(),
                reason: format!("footer `{key}` is not JSON: {e}"),
            })
        };
        let params = json("rubgen.parameters")?;
        let summary = json("rubgen.summary")?;
        let num = |v: &Value, key: &str| -> Result<f64, PlotError> {
            v[key].as_f64().ok_or_else(|| PlotError::NotRubgenOutput {
                path: path.clone(),
                reason: format!("footer metadata lacks the number `{key}`"),
            })
        };
        let history = history_of(table)?;
        if history.len() < 16 {
            return Err(PlotError::MissingData {
                kind: "any run plot".into(),
                path,
                missing: format!("it holds {} time steps, too few to plot", history.len()),
            });
        }
        let window_t0 =
            summary["window_s"][0]
                .as_f64()
                .ok_or_else(|| PlotError::NotRubgenOutput {
                    path: path.clone(),
                    reason: "`rubgen.summary` has no `window_s`".into(),
                })?;
        let window_start = history
            .time_s
            .iter()
            .position(|&t| t >= window_t0 - 1e-9)
            .unwrap_or(0);
        let e = num(&params, "eccentricity_m")?;
        let angle = num(&params, "eccentricity_angle_rad")?;
        Ok(RunData {
            window_start,
            speed_hz: num(&params, "speed_hz")?,
            sample_rate_hz: num(&summary, "sample_rate_hz")?,
            clearance_m: num(&params, "clearance_m")?,
            casing_centre_m: [e * angle.cos(), e * angle.sin()],
            model: json_str(&params["model"]),
            labels: RunLabels {
                regime: json_str(&summary["regime"]),
                periodicity: json_str(&summary["periodicity_label"]),
                whirl: json_str(&summary["whirl_direction"]),
                contact_fraction: summary["contact_fraction"].as_f64().unwrap_or(f64::NAN),
                rub_to_unbalance_force_ratio: summary["rub_to_unbalance_force_ratio"]
                    .as_f64()
                    .unwrap_or(f64::NAN),
            },
            source: path,
            history,
        })
    }

    /// The sample range of the last `revolutions` revolutions of the
    /// analysis window (the whole window when `None` or longer than it).
    pub fn window(&self, revolutions: Option<usize>) -> Range<usize> {
        let end = self.history.len();
        let start = match revolutions {
            Some(n) => {
                let samples = (n as f64 * self.sample_rate_hz / self.speed_hz).ceil() as usize;
                end.saturating_sub(samples + 1).max(self.window_start)
            }
            None => self.window_start,
        };
        start.min(end)..end
    }

    /// Revolutions in a sample range.
    pub fn revolutions_in(&self, range: &Range<usize>) -> f64 {
        range.len().saturating_sub(1) as f64 * self.speed_hz / self.sample_rate_hz
    }

    /// Casing offset from the bearing axis, m.
    pub fn eccentricity_m(&self) -> f64 {
        self.casing_centre_m[0].hypot(self.casing_centre_m[1])
    }

    /// "70 Hz, flexible casing, concentric" and the like.
    pub fn description(&self) -> String {
        let stator = match self.model.as_str() {
            "rigid-ring" => "rigid ring",
            "flexible" => "flexible casing",
            other => other,
        };
        let e = self.eccentricity_m();
        let geometry = if e > 0.0 {
            format!("eccentric {:.1} mm", 1e3 * e)
        } else {
            "concentric".into()
        };
        format!("{} Hz, {stator}, {geometry}", fmt_hz(self.speed_hz))
    }

    /// "rub_dominated, period-1, forward whirl, contact 100 %, rub/unbalance 2.12".
    pub fn label_line(&self) -> String {
        let l = &self.labels;
        format!(
            "{}, {}, {} whirl, contact {:.0} %, rub/unbalance force {:.2}",
            l.regime,
            l.periodicity,
            l.whirl,
            100.0 * l.contact_fraction,
            l.rub_to_unbalance_force_ratio
        )
    }
}

/// A speed without trailing zeros: 70, 47.5.
pub fn fmt_hz(v: f64) -> String {
    super::style::trimmed(2, v)
}

fn json_str(v: &Value) -> String {
    v.as_str().unwrap_or("?").to_string()
}

/// The [`History`] columns of a time-history table.
fn history_of(t: &Table) -> Result<History, PlotError> {
    let f = |name: &str| -> Result<Vec<f64>, PlotError> { Ok(t.f64s(name)?.to_vec()) };
    let nodes = t
        .i64s("nodes_in_contact")?
        .iter()
        .map(|&n| n.clamp(0, i64::from(u32::MAX)) as u32)
        .collect();
    let samples = t.f64s("time_s")?.len();
    let optional = |name: &str| f(name).unwrap_or_else(|_| vec![0.0; samples]);
    Ok(History {
        time_s: f("time_s")?,
        disk_x_m: f("disk_x_m")?,
        disk_y_m: f("disk_y_m")?,
        disk_vx_m_per_s: f("disk_vx_m_per_s")?,
        disk_vy_m_per_s: f("disk_vy_m_per_s")?,
        casing_x_m: f("casing_x_m")?,
        casing_y_m: f("casing_y_m")?,
        rub_fx_n: f("rub_fx_n")?,
        rub_fy_n: f("rub_fy_n")?,
        normal_force_n: f("normal_force_n")?,
        unbalance_fx_n: f("unbalance_fx_n")?,
        unbalance_fy_n: f("unbalance_fy_n")?,
        penetration_m: f("penetration_m")?,
        // Written only for a rotor on a foundation: zero otherwise.
        frame_x_m: optional("frame_x_m"),
        frame_y_m: optional("frame_y_m"),
        housing_m: [
            [optional("housing1_x_m"), optional("housing1_y_m")],
            [optional("housing2_x_m"), optional("housing2_y_m")],
        ],
        nodes_in_contact: nodes,
    })
}

/// Which probe pair a run plot shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// The disk centre (the paper's rotor response).
    Rotor,
    /// The casing probe: the ring node at 90° of the flexible casing, or
    /// the rigid ring itself (the paper's stator node).
    Casing,
}

impl Channel {
    /// The (x, y) displacement histories of this channel, m.
    pub fn signals(self, run: &RunData) -> (&[f64], &[f64]) {
        let h = &run.history;
        match self {
            Channel::Rotor => (&h.disk_x_m, &h.disk_y_m),
            Channel::Casing => (&h.casing_x_m, &h.casing_y_m),
        }
    }

    /// What the channel is, for titles.
    pub fn name(self, model: &str) -> &'static str {
        match (self, model) {
            (Channel::Rotor, _) => "disk centre",
            (Channel::Casing, "rigid-ring") => "rigid ring",
            (Channel::Casing, _) => "casing node at 90°",
        }
    }

    /// The colour of the channel's traces: blue rotor, orange casing.
    pub fn color(self) -> plotters::style::RGBColor {
        match self {
            Channel::Rotor => super::style::BLUE,
            Channel::Casing => super::style::ORANGE,
        }
    }

    /// "Rotor" or "Casing", for titles.
    pub fn title(self) -> &'static str {
        match self {
            Channel::Rotor => "Rotor",
            Channel::Casing => "Casing",
        }
    }
}
