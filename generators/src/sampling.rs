//! Scenario sampling: plain random or Latin hypercube, both deterministic
//! functions of (recipe, seed, index).
//!
//! # Probability levels
//!
//! Every sampled quantity has a fixed *slot* `d` ([`Slot`]); scenario i's
//! level `u[i][d]` ∈ [0, 1) is mapped through the distribution's quantile
//! function. The raw variate `v[i][d]` is the `d`-th `u64` word of the
//! stream `(seed, Parameters, attempt, i)` turned into [0, 1) by
//! [`crate::seeding::unit_f64`]. Then:
//!
//! * **random**: `u = v`;
//! * **latin-hypercube**: `u = (π_d(i) + v) / N`, with `π_d` a permutation
//!   of `0..N` (N = recipe scenarios) per slot. `π_d` is a keyed bijection
//!   — a 6-round Feistel network on ⌈log₂N⌉ (rounded up to even) bits with
//!   cycle walking, round keys from the stream `(seed, LatinHypercube, d)` —
//!   so any shard computes `π_d(i)` for its own i in O(1) time and memory,
//!   and every stratum `[k/N, (k+1)/N)` of every slot holds exactly one
//!   scenario. Scenario i then depends on N (not on any other scenario);
//!   under plain random sampling it does not even depend on N.
//! * **stratified-speed-unbalance balance** replaces the speed and
//!   unbalance levels by `(cell + u)/bins` for the scenario's cell
//!   `i mod (speed_bins · unbalance_bins)`;
//! * **rejection attempts ≥ 1** use plain random levels from the attempt's
//!   own stream (a fresh, independent candidate for the slot).

use crate::categories::Sampling;
use crate::recipe::{Balance, Recipe};
use crate::scenario::ScenarioParams;
use crate::seeding::{Purpose, mix64, stream, stream_for_attempt, unit_f64};

/// Feistel rounds of the Latin-hypercube permutation.
const FEISTEL_ROUNDS: usize = 6;

/// The sampling slots, in their fixed order (the word offset in the
/// parameter stream). Append new slots at the end; never reorder.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(usize)]
pub enum Slot {
    /// Stator model.
    Model,
    /// Disk mass.
    DiskMass,
    /// Disk diametral inertia.
    DiskDiametralInertia,
    /// Disk polar inertia.
    DiskPolarInertia,
    /// Shaft diameter scale.
    ShaftDiameterScale,
    /// Bearing stiffness.
    BearingStiffness,
    /// Bearing damping.
    BearingDamping,
    /// Casing thickness.
    CasingThickness,
    /// Casing length.
    CasingLength,
    /// Casing boundary condition.
    CasingBoundaryCondition,
    /// Casing damping ratio.
    CasingDampingRatio,
    /// Clearance.
    Clearance,
    /// Eccentricity magnitude.
    Eccentricity,
    /// Eccentricity angle.
    EccentricityAngle,
    /// Speed.
    Speed,
    /// Unbalance magnitude.
    Unbalance,
    /// Unbalance phase.
    UnbalancePhase,
    /// Friction coefficient.
    Friction,
    /// Contact stiffness.
    ContactStiffness,
    /// Disk white-noise SNR.
    DiskWhiteSnr,
    /// Disk pink-noise SNR.
    DiskPinkSnr,
    /// Casing white-noise SNR.
    CasingWhiteSnr,
    /// Casing pink-noise SNR.
    CasingPinkSnr,
    /// Disk-probe noise floor.
    DiskNoiseFloor,
    /// Casing-sensor noise floor.
    CasingNoiseFloor,
    /// Casing bore radius.
    CasingInnerRadius,
    /// Shaft Rayleigh α (slots are appended, so that adding one leaves
    /// every earlier slot's draws unchanged).
    RotorAlpha,
    /// Shaft Rayleigh β.
    RotorBeta,
    /// Rigid ground or pedestals on a frame.
    Mounting,
    /// Pedestal mass.
    PedestalMass,
    /// Pedestal natural frequency.
    PedestalFreq,
    /// Pedestal damping ratio.
    PedestalDamping,
    /// Frame mass.
    FrameMass,
    /// Frame natural frequency.
    FrameFreq,
    /// Frame damping ratio.
    FrameDamping,
    /// Housing-accelerometer white-noise SNR.
    HousingWhiteSnr,
    /// Housing-accelerometer pink-noise SNR.
    HousingPinkSnr,
    /// Housing-accelerometer noise floor.
    HousingNoiseFloor,
    /// RMS of the ambient force on the frame.
    AmbientForce,
}

/// Number of slots.
pub const SLOTS: usize = Slot::AmbientForce as usize + 1;

/// The probability levels of one candidate, one per slot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Levels(pub [f64; SLOTS]);

impl Levels {
    /// The level of a slot.
    pub fn get(&self, slot: Slot) -> f64 {
        self.0[slot as usize]
    }
}

/// A keyed permutation of `0..n` (Feistel network + cycle walking).
#[derive(Debug, Clone, PartialEq, Eq)]
struct Permutation {
    n: u64,
    half_bits: u32,
    keys: [u64; FEISTEL_ROUNDS],
}

impl Permutation {
    fn new(n: u64, seed: u64, slot: usize) -> Self {
        let bits = (64 - n.saturating_sub(1).leading_zeros()).max(2);
        let half_bits = bits.div_ceil(2);
        let mut rng = stream(seed, Purpose::LatinHypercube, slot as u64);
        let keys = std::array::from_fn(|_| rand::RngCore::next_u64(&mut rng));
        Permutation { n, half_bits, keys }
    }

    fn round_trip(&self, x: u64) -> u64 {
        let mask = (1u64 << self.half_bits) - 1;
        let (mut left, mut right) = (x >> self.half_bits, x & mask);
        for k in self.keys {
            let next = left ^ (mix64(right ^ k) & mask);
            left = right;
            right = next;
        }
        (left << self.half_bits) | right
    }

    /// π(i) for i < n.
    fn apply(&self, i: u64) -> u64 {
        let mut x = i;
        loop {
            x = self.round_trip(x);
            if x < self.n {
                return x;
            }
        }
    }
}

/// Samples the scenarios of one recipe. Cheap to build (the Latin
/// hypercube keys only); every method is a pure function of (recipe,
/// index, attempt).
#[derive(Debug, Clone)]
pub struct Sampler<'r> {
    recipe: &'r Recipe,
    permutations: Option<Vec<Permutation>>,
}

impl<'r> Sampler<'r> {
    /// A sampler for a (validated) recipe.
    pub fn new(recipe: &'r Recipe) -> Self {
        let permutations = (recipe.sampling == Sampling::LatinHypercube).then(|| {
            (0..SLOTS)
                .map(|d| Permutation::new(recipe.scenarios, recipe.seed, d))
                .collect()
        });
        Sampler {
            recipe,
            permutations,
        }
    }

    /// The recipe being sampled.
    pub fn recipe(&self) -> &'r Recipe {
        self.recipe
    }

    /// The probability levels of slot `index`, candidate `attempt`.
    pub fn levels(&self, index: u64, attempt: u32) -> Levels {
        let r = self.recipe;
        let mut rng = stream_for_attempt(r.seed, Purpose::Parameters, index, attempt);
        let mut u: [f64; SLOTS] = std::array::from_fn(|_| unit_f64(&mut rng));
        if let (Some(perms), 0) = (&self.permutations, attempt) {
            let n = r.scenarios as f64;
            for (ud, p) in u.iter_mut().zip(perms) {
                *ud = (p.apply(index % r.scenarios) as f64 + *ud) / n;
            }
        }
        if let Balance::StratifiedSpeedUnbalance {
            speed_bins,
            unbalance_bins,
        } = r.balance
        {
            let (s, k) = stratum_cell(index, speed_bins, unbalance_bins);
            let (sb, ub) = (f64::from(speed_bins), f64::from(unbalance_bins));
            u[Slot::Speed as usize] =
                ((f64::from(s) + u[Slot::Speed as usize]) / sb).min(1.0 - f64::EPSILON);
            u[Slot::Unbalance as usize] =
                ((f64::from(k) + u[Slot::Unbalance as usize]) / ub).min(1.0 - f64::EPSILON);
        }
        Levels(u)
    }

    /// Scenario `index` (attempt 0).
    pub fn sample(&self, index: u64) -> ScenarioParams {
        self.sample_attempt(index, 0)
    }

    /// Candidate `attempt` of slot `index` (rejection balancing).
    pub fn sample_attempt(&self, index: u64, attempt: u32) -> ScenarioParams {
        let r = self.recipe;
        let u = self.levels(index, attempt);
        let (ro, ca, co, op) = (&r.rotor, &r.casing, &r.contact, &r.operation);
        let fo = &r.foundation;
        ScenarioParams {
            scenario_index: index,
            group_id: index,
            attempt,
            model: r.model.pick(u.get(Slot::Model)),
            disk_mass_kg: ro.disk_mass_kg.quantile(u.get(Slot::DiskMass)),
            disk_diametral_inertia_kgm2: ro
                .disk_diametral_inertia_kgm2
                .quantile(u.get(Slot::DiskDiametralInertia)),
            disk_polar_inertia_kgm2: ro
                .disk_polar_inertia_kgm2
                .quantile(u.get(Slot::DiskPolarInertia)),
            shaft_diameter_scale: ro
                .shaft_diameter_scale
                .quantile(u.get(Slot::ShaftDiameterScale)),
            bearing_stiffness_n_per_m: ro
                .bearing_stiffness_n_per_m
                .quantile(u.get(Slot::BearingStiffness)),
            bearing_damping_ns_per_m: ro
                .bearing_damping_ns_per_m
                .quantile(u.get(Slot::BearingDamping)),
            rotor_alpha_per_s: ro.rotor_alpha_per_s.quantile(u.get(Slot::RotorAlpha)),
            rotor_beta_s: ro.rotor_beta_s.quantile(u.get(Slot::RotorBeta)),
            mounting: fo.mounting.pick(u.get(Slot::Mounting)),
            pedestal_mass_kg: fo.pedestal_mass_kg.quantile(u.get(Slot::PedestalMass)),
            pedestal_freq_hz: fo.pedestal_freq_hz.quantile(u.get(Slot::PedestalFreq)),
            pedestal_damping_ratio: fo
                .pedestal_damping_ratio
                .quantile(u.get(Slot::PedestalDamping)),
            frame_mass_kg: fo.frame_mass_kg.quantile(u.get(Slot::FrameMass)),
            frame_freq_hz: fo.frame_freq_hz.quantile(u.get(Slot::FrameFreq)),
            frame_damping_ratio: fo.frame_damping_ratio.quantile(u.get(Slot::FrameDamping)),
            ambient_force_rms_n: fo.ambient_force_rms_n.quantile(u.get(Slot::AmbientForce)),
            casing_inner_radius_m: ca.inner_radius_m.quantile(u.get(Slot::CasingInnerRadius)),
            casing_thickness_m: ca.thickness_m.quantile(u.get(Slot::CasingThickness)),
            casing_length_m: ca.length_m.quantile(u.get(Slot::CasingLength)),
            casing_boundary_condition: ca
                .boundary_condition
                .pick(u.get(Slot::CasingBoundaryCondition)),
            casing_damping_ratio: ca.damping_ratio.quantile(u.get(Slot::CasingDampingRatio)),
            casing_circumferential_elements: ca.circumferential_elements,
            clearance_m: co.clearance_m.quantile(u.get(Slot::Clearance)),
            eccentricity_m: co.eccentricity_m.quantile(u.get(Slot::Eccentricity)),
            eccentricity_angle_rad: co
                .eccentricity_angle_rad
                .quantile(u.get(Slot::EccentricityAngle)),
            speed_hz: op.speed_hz.quantile(u.get(Slot::Speed)),
            unbalance_kgm: op.unbalance_kgm.quantile(u.get(Slot::Unbalance)),
            unbalance_phase_rad: op.unbalance_phase_rad.quantile(u.get(Slot::UnbalancePhase)),
            friction_coefficient: co.friction_coefficient.quantile(u.get(Slot::Friction)),
            contact_stiffness_n_per_m: co
                .contact_stiffness_n_per_m
                .quantile(u.get(Slot::ContactStiffness)),
            balance_stratum: match r.balance {
                Balance::StratifiedSpeedUnbalance {
                    speed_bins,
                    unbalance_bins,
                } => Some((index % (u64::from(speed_bins) * u64::from(unbalance_bins))) as u32),
                _ => None,
            },
            balance_target: rejection_target(&r.balance, index).map(str::to_string),
        }
    }
}

/// Scenario `index` of `recipe` (a one-off [`Sampler`]; build a `Sampler`
/// once when sampling many).
pub fn sample_scenario(recipe: &Recipe, index: u64) -> ScenarioParams {
    Sampler::new(recipe).sample(index)
}

/// The (speed bin, unbalance bin) of slot `index` under stratified
/// balancing: cell `c = index mod (S·U)`, speed bin `c / U`, unbalance bin
/// `c mod U`.
pub fn stratum_cell(index: u64, speed_bins: u32, unbalance_bins: u32) -> (u32, u32) {
    let cells = u64::from(speed_bins.max(1)) * u64::from(unbalance_bins.max(1));
    let c = index % cells;
    (
        (c / u64::from(unbalance_bins.max(1))) as u32,
        (c % u64::from(unbalance_bins.max(1))) as u32,
    )
}

/// The target class of slot `index` under rejection balancing
/// (`classes[index mod len]`), `None` for other strategies.
pub fn rejection_target(balance: &Balance, index: u64) -> Option<&str> {
    match balance {
        Balance::Rejection { classes, .. } if !classes.is_empty() => {
            Some(classes[(index % classes.len() as u64) as usize].as_str())
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn feistel_is_a_permutation_for_awkward_sizes() {
        for n in [1u64, 2, 3, 5, 17, 64, 100, 1000, 1025] {
            let p = Permutation::new(n, 7, 3);
            let mut seen = vec![false; n as usize];
            for i in 0..n {
                let j = p.apply(i) as usize;
                assert!(!seen[j], "n {n}: {j} twice");
                seen[j] = true;
            }
        }
    }

    #[test]
    fn stratum_cells_cycle_over_the_grid() {
        assert_eq!(stratum_cell(0, 3, 2), (0, 0));
        assert_eq!(stratum_cell(1, 3, 2), (0, 1));
        assert_eq!(stratum_cell(5, 3, 2), (2, 1));
        assert_eq!(stratum_cell(6, 3, 2), (0, 0));
    }
}
