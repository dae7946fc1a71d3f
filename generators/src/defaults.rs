//! Every default a recipe falls back to, in one place, each with its reason.
//!
//! Paper = Liu, Lu & Feng, Aerospace 2026, 13, 298 (Table 1, section 3);
//! the README's "The default rotor" explains how its rotor is read. Values the paper does
//! not give are marked as choices. The root package has its own copies of the
//! model defaults (rotor, casing, contact); these must agree with them, and
//! the pipeline's tests should check it.

/// Radial clearance, m: the paper's rigid-ring r0 = 10 mm, and Table 1's
/// casing inner diameter 400 mm against the 380 mm disk.
pub const CLEARANCE_M: f64 = 0.010;
/// Casing-centre offset, m: 0 = the paper's concentric configuration.
pub const ECCENTRICITY_M: f64 = 0.0;
/// Direction of the casing-centre offset from the x axis, rad (choice: +x).
pub const ECCENTRICITY_ANGLE_RAD: f64 = 0.0;
/// Spin speed, Hz: the paper's rigid-ring case and its intermittent-rub case.
pub const SPEED_HZ: f64 = 70.0;
/// Unbalance, kg·m. Not given by the paper. README, "The default rotor": the disk's
/// linear 1X response at 70 Hz is ≈ 0.045 m per kg·m, so ≈ 0.22 kg·m (a
/// blade-loss-like load) brings a 10 mm clearance into contact at 70 Hz.
/// Equal to the solver's provisional default (`rubgen::solve::rub::defaults`,
/// checked by the root test `tests/generate/defaults_agree.rs`).
pub const UNBALANCE_KGM: f64 = 0.25;
/// Angular position of the unbalance at t = 0, rad (choice).
pub const UNBALANCE_PHASE_RAD: f64 = 0.0;
/// Coulomb friction coefficient: the paper's μ = 0.1 (its rigid-ring
/// section). Bounded on the default machine thanks to its shaft damping
/// ([`ROTOR_BETA_S`]); equal to the solver's default (checked by the root
/// test `tests/generate/defaults_agree.rs`).
pub const FRICTION_COEFFICIENT: f64 = 0.1;
/// Contact stiffness per ring node (and the rigid ring's support
/// stiffness), N/m: the paper's k = 1e7 N/m.
pub const CONTACT_STIFFNESS_N_PER_M: f64 = 1e7;
/// Equivalent disk mass, kg: fitted to the paper's 48.1 / 151.9 Hz critical
/// speeds (README, "The default rotor").
pub const DISK_MASS_KG: f64 = 38.5;
/// Disk diametral inertia, kg·m² (same fit).
pub const DISK_DIAMETRAL_INERTIA_KGM2: f64 = 0.130;
/// Disk polar inertia, kg·m² (same fit; twice the diametral, a thin disk).
pub const DISK_POLAR_INERTIA_KGM2: f64 = 0.260;
/// Multiplier on every shaft diameter of Table 1 (1 = the paper's shaft).
pub const SHAFT_DIAMETER_SCALE: f64 = 1.0;
/// Bearing stiffness, N/m, both bearings, x and y: paper Table 1.
pub const BEARING_STIFFNESS_N_PER_M: f64 = 1e7;
/// Bearing damping, N·s/m: paper Table 1.
pub const BEARING_DAMPING_NS_PER_M: f64 = 1000.0;
/// Rayleigh structural damping of the shaft, mass-proportional α, 1/s:
/// none (the default machine's damping is stiffness-proportional only,
/// [`ROTOR_BETA_S`]).
pub const ROTOR_ALPHA_PER_S: f64 = 0.0;
/// Rayleigh structural damping of the shaft, stiffness-proportional β, s:
/// the default machine's 1.2e-3 s (not in the paper, whose Table 1 lists the
/// bearings' damping only): with μ = 0.1 the whirl-balance law then puts the
/// friction-driven backward whirl at the paper's ≈ 80 Hz (ζ₁ ≈ 5.4 %; the
/// root crate's `model::rotor::default_rotor::DEFAULT_MACHINE_BETA_S`,
/// checked equal by `tests/generate/defaults_agree.rs`).
pub const ROTOR_BETA_S: f64 = 1.2e-3;
/// Largest accepted α, 1/s (the root crate's
/// `model::rotor::structural_damping::MAX_ALPHA_PER_S`; checked equal by
/// `tests/generate/defaults_agree.rs`).
pub const MAX_ROTOR_ALPHA_PER_S: f64 = 1e4;
/// Largest accepted β, s (the root crate's `MAX_BETA_S`, checked equal).
pub const MAX_ROTOR_BETA_S: f64 = 0.1;
/// Casing bore (inner) radius, m: paper Table 1's 400 mm casing inner
/// diameter. The disk's rim radius is the bore less the clearance (0.19 m, the
/// paper's 380 mm disk, at the default 10 mm clearance): a casing family keeps
/// its bore, and the clearance varies with the rotor, so scenarios that differ
/// only in clearance share one reduced casing model.
pub const CASING_INNER_RADIUS_M: f64 = 0.200;
/// Casing wall thickness, m. Not given by the paper: 5 mm puts the casing's
/// lowest modes at the paper's reported 550 / 564 Hz (root casing defaults).
pub const CASING_THICKNESS_M: f64 = 0.005;
/// Casing length, m. Not given by the paper; chosen with the thickness.
pub const CASING_LENGTH_M: f64 = 0.32;
/// Casing damping ratio: 1 % of critical, a bolted sheet-steel casing.
pub const CASING_DAMPING_RATIO: f64 = 0.01;
/// Casing nodes on the rub ring: the paper's 64 circumferential elements.
pub const CASING_CIRCUMFERENTIAL_ELEMENTS: usize = 64;

/// Integration step, s: the solver's default (100 steps per revolution at
/// 100 Hz), i.e. a 10 kHz simulation rate.
pub const DT_S: f64 = 1e-4;
/// Minimum settling time before recording, s: about three decay times of
/// the paper rotor's ≈ 1 %-damped first mode (τ ≈ 0.29 s).
pub const SETTLE_S: f64 = 1.0;
/// Longest simulated time per scenario (settling + record), s.
pub const MAX_DURATION_S: f64 = 20.0;
/// Recorded duration after settling, s.
pub const RECORD_S: f64 = 1.0;
/// Output sample rate, Hz: the 4x decimation of the 10 kHz simulation rate
/// (the output rate must divide it). Its alias-free band, 0.4 · fs =
/// 1 kHz, holds 5X of 110 Hz and the casing's lowest modes (≈ 550 Hz).
pub const SAMPLE_RATE_HZ: f64 = 2500.0;
/// Analysis window length, s: 0.5 s gives 2 Hz resolution and 20
/// revolutions at 40 Hz.
pub const WINDOW_S: f64 = 0.5;
/// Analysis windows per scenario.
pub const WINDOWS_PER_SCENARIO: usize = 2;
/// Low corner of pink noise, Hz: below it the spectrum is flat (a 1/f
/// process has unbounded power at DC).
pub const PINK_LOW_HZ: f64 = 1.0;
/// Absolute noise floor of a displacement channel (the disk probes, and
/// casing sensors with `casing_quantity = "displacement"`), m RMS over the
/// recorded band [0, fs/2]: 0.5 µm. Choice, reasoned: an API 670 eddy-current
/// probe system (probe, extension cable, proximitor) has a scale factor of
/// 7.87 mV/µm (200 mV/mil), and its recorded noise (demodulator ripple and
/// electronic noise, cable pickup, the monitor's or DAQ's input) is of the
/// order of a few mV RMS, i.e. a few tenths of a µm; 0.5 µm RMS ≈ 3.9 mV
/// RMS lies mid-way in the 0.1–1 µm RMS range usually quoted. It is far
/// below the probe's linearity tolerance (±25 µm, API 670) and below the
/// few-µm runout a real shaft shows (modelled separately, `noise.runout`).
pub const DISPLACEMENT_FLOOR_RMS_M: f64 = 5e-7;
/// Absolute noise floor of an acceleration channel (casing accelerometers),
/// m/s² RMS over the recorded band [0, fs/2]: 5e-3 m/s² ≈ 0.5 mg. Choice,
/// reasoned: general-purpose 100 mV/g ICP (IEPE) accelerometers specify a
/// broadband electrical noise ("resolution") of order 1e-4–1e-3 g RMS over
/// about 1 Hz–10 kHz (Ono Sokki, for example, quotes 0.004 m/s² RMS
/// detector noise for a built-in-amplifier accelerometer). Integrated over
/// the default recorded band (1.25 kHz) a white density would give less,
/// but ICP noise rises towards low frequencies (1/f) where the rub's 1X
/// and sub-harmonics lie, and plant cabling adds pickup, so 5e-3 m/s²
/// (inside the 1e-3–1e-2 m/s² range of such sensors in service) is kept.
pub const ACCELERATION_FLOOR_RMS_M_PER_S2: f64 = 5e-3;

/// Train / validation / test fractions: the usual 80/10/10.
pub const SPLITS: [f64; 3] = [0.8, 0.1, 0.1];
/// Regime classes a rejection-balanced recipe aims at, in the root
/// package's code order (`src/solve/rub/regime.rs`, `Regime::as_str`).
pub const REGIME_CLASSES: [&str; 4] =
    ["no_rub", "partial_rub", "full_annular_rub", "rub_dominated"];
/// Candidate draws per scenario slot before a rejection-balanced recipe
/// accepts a miss.
pub const MAX_ATTEMPTS: u32 = 8;
/// Draws per slot that severity pre-screening may discard before the
/// next draw is simulated regardless (each costs one frequency-domain
/// solve of the rotor, microseconds).
pub const SCREEN_DRAWS: u32 = 200;
/// Consecutive slots (global indices `g·G .. (g+1)·G`) whose candidates a
/// rejection-balanced recipe with `keep_any` shares: a multiple of the four
/// regime classes, so every group holds the same quota of each target when
/// all four are aimed at, and small enough that a group's held runs stay
/// a few tens of MB.
pub const KEEP_ANY_GROUP_SLOTS: u64 = 16;

/// Pedestal mass, kg, when a recipe mounts the rotor on pedestals on a
/// frame and leaves the key out: of the order of the rotor's own mass per
/// bearing (the default rotor is about 62 kg, disk and shaft).
pub const PEDESTAL_MASS_KG: f64 = 40.0;
/// A pedestal's own natural frequency on a rigid mount, Hz (k = m (2πf)²).
pub const PEDESTAL_FREQ_HZ: f64 = 300.0;
/// A pedestal's damping ratio (c = 2ζ√(km)).
pub const PEDESTAL_DAMPING_RATIO: f64 = 0.05;
/// Frame mass, kg (without the stator, whose mass the solver adds).
pub const FRAME_MASS_KG: f64 = 150.0;
/// The frame's own natural frequency on its springs, Hz.
pub const FRAME_FREQ_HZ: f64 = 150.0;
/// The frame's damping ratio.
pub const FRAME_DAMPING_RATIO: f64 = 0.05;
/// Band of the ambient force on the frame, Hz: from below the slowest
/// running speed to the top of a casing accelerometer's usual band.
pub const AMBIENT_BAND_HZ: [f64; 2] = [5.0, 1000.0];
