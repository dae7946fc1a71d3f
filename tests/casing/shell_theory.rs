//! V3 (docs/validation.md): the simply supported casing against exact
//! thin-shell theory, plus the thin-ring limit and the rigid-body count.
//!
//! Reference: the Navier solution of the shear-diaphragm cylinder with the
//! Sanders–Koiter strain–displacement relations (Leissa 1973, NASA SP-288,
//! ch. 2; Soedel, Vibrations of Shells and Plates, ch. 13), solved in
//! closed form by its characteristic cubic in `validation`.

use rubgen::model::casing::element::MassMatrix;
use rubgen::model::casing::validation::{
    Cylinder, ShellTheory, ss_cylinder_frequencies_hz, thin_ring_frequency_hz,
};
use rubgen::model::casing::{BoundaryCondition, CasingModel, CasingParams, Component};

fn ss_params(axial: usize, circ: usize, mass: MassMatrix) -> CasingParams {
    CasingParams {
        bc: BoundaryCondition::SimplySupported,
        axial_elements: axial,
        circumferential_elements: circ,
        mass_matrix: mass,
        ..Default::default()
    }
}

fn cylinder(p: &CasingParams) -> Cylinder {
    Cylinder {
        radius_m: p.mid_surface_radius_m(),
        thickness_m: p.thickness_m,
        length_m: p.length_m,
        youngs_modulus_pa: p.material.youngs_modulus_pa,
        density_kg_m3: p.material.density_kg_m3,
        poisson_ratio: p.material.poisson_ratio,
    }
}

/// The `count` lowest (m, n ≥ 1) pairs of shell theory, with frequency.
fn lowest_theory_modes(c: &Cylinder, count: usize) -> Vec<(usize, usize, f64)> {
    let mut all: Vec<(usize, usize, f64)> = (1..=4)
        .flat_map(|m| (1..=14).map(move |n| (m, n)))
        .map(|(m, n)| {
            (
                m,
                n,
                ss_cylinder_frequencies_hz(c, m, n, ShellTheory::Sanders)[0],
            )
        })
        .collect();
    all.sort_by(|a, b| a.2.total_cmp(&b.2));
    all.truncate(count);
    all
}

/// Relative errors (FE / theory − 1) of the lowest `count` theory modes,
/// matching FE modes by their identified (m, n).
fn errors(p: &CasingParams, count: usize) -> Vec<(usize, usize, f64, f64)> {
    let c = cylinder(p);
    let modes = CasingModel::new(p).unwrap().modes(Some(16)).unwrap();
    lowest_theory_modes(&c, count)
        .into_iter()
        .map(|(m, n, f_th)| {
            let fe = modes
                .iter()
                .find(|md| md.m == m && md.n == n && md.dominant == Component::Radial)
                .unwrap_or_else(|| panic!("no FE mode identified as (m, n) = ({m}, {n})"));
            (m, n, f_th, fe.freq_hz / f_th - 1.0)
        })
        .collect()
}

fn max_abs(e: &[(usize, usize, f64, f64)]) -> f64 {
    e.iter().map(|x| x.3.abs()).fold(0.0, f64::max)
}

/// V3: lowest 10 (m, n) pairs within 2 % at the paper's 10 x 64 mesh
/// (V3's tolerance for a default-class mesh, docs/validation.md).
#[test]
fn simply_supported_lowest_ten_within_two_percent_at_default_mesh() {
    let e = errors(&ss_params(10, 64, MassMatrix::Lumped), 10);
    for (m, n, f, err) in &e {
        assert!(
            err.abs() < 0.02,
            "(m, n) = ({m}, {n}): theory {f:.1} Hz, FE error {:.2} %",
            err * 100.0
        );
    }
}

/// V3: converging with refinement. Consistent mass: the worst error more
/// than halves per mesh doubling (a second-order element) and is positive
/// (stiffness and consistent mass both over-estimate frequency). Lumped
/// mass: its under-estimate partly cancels the stiffness error, so the worst
/// error falls less regularly; it must fall at each doubling. (At 40 x 256
/// both settle 0.1–0.9 % below Sanders for n ≥ 6: the Mindlin element has
/// transverse shear and rotary inertia, which Kirchhoff-based shell theory
/// omits, an O((nt/R)²) effect.)
#[test]
fn simply_supported_converges_with_refinement() {
    let worst = |a, c, mass| max_abs(&errors(&ss_params(a, c, mass), 10));
    let (c1, c2) = (
        worst(10, 64, MassMatrix::Consistent),
        worst(20, 128, MassMatrix::Consistent),
    );
    assert!(c2 < 0.5 * c1, "consistent: worst error {c1:.4} -> {c2:.4}");
    let fine = errors(&ss_params(20, 128, MassMatrix::Consistent), 10);
    assert!(
        fine.iter().all(|x| x.3 > 0.0),
        "consistent mass should converge from above: {fine:?}"
    );
    let lumped: Vec<f64> = [(5, 32), (10, 64), (20, 128)]
        .iter()
        .map(|&(a, c)| worst(a, c, MassMatrix::Lumped))
        .collect();
    assert!(
        lumped.windows(2).all(|w| w[1] < w[0]),
        "lumped: worst errors {lumped:?}"
    );
}

/// The convergence table of the closing note:
/// `cargo test --test casing -- shell_theory --ignored --nocapture`.
#[test]
#[ignore = "prints the V3 convergence table (about 4 s)"]
fn print_convergence_table() {
    let c = cylinder(&ss_params(10, 64, MassMatrix::Lumped));
    let meshes = [(5, 32), (10, 64), (20, 128), (40, 256)];
    for mass in [MassMatrix::Lumped, MassMatrix::Consistent] {
        println!("\n{mass:?} mass; error of FE vs Sanders (Donnell given for reference)");
        print!("{:>6} {:>10} {:>10}", "(m,n)", "Sanders Hz", "Donnell Hz");
        for (a, n) in meshes {
            print!(" {:>9}", format!("{a}x{n}"));
        }
        println!();
        let table: Vec<_> = meshes
            .iter()
            .map(|&(a, n)| errors(&ss_params(a, n, mass), 12))
            .collect();
        for (row, &(m, n, f)) in lowest_theory_modes(&c, 12).iter().enumerate() {
            let d = ss_cylinder_frequencies_hz(&c, m, n, ShellTheory::Donnell)[0];
            print!("{:>6} {f:>10.1} {d:>10.1}", format!("({m},{n})"));
            for t in &table {
                print!(" {:>8.2}%", t[row].3 * 100.0);
            }
            println!();
        }
    }
}

/// Thin-ring limit: a free 5 mm wide, 5 mm thick ring (one axial element)
/// against ω² = EI n²(n²−1)² / (ρA R⁴ (n²+1)) for n = 2, 3. Tolerance 1 %:
/// the formula neglects extension, shear and rotary inertia (O((t/R)² n²) ≈
/// 0.6 % at n = 3) and the 64-facet polygon adds O((π/64)²) ≈ 0.2 %.
#[test]
fn ring_in_plane_bending_matches_thin_ring_formula() {
    let p = CasingParams {
        thickness_m: 0.005,
        length_m: 0.005,
        axial_elements: 1,
        circumferential_elements: 64,
        bc: BoundaryCondition::Free,
        ..Default::default()
    };
    let modes = CasingModel::new(&p).unwrap().modes(Some(4)).unwrap();
    let mat = p.material;
    for n in [2, 3] {
        let fe = modes
            .iter()
            .find(|md| md.n == n && md.dominant == Component::Radial)
            .expect("in-plane ring mode");
        let f = thin_ring_frequency_hz(
            p.mid_surface_radius_m(),
            p.length_m,
            p.thickness_m,
            mat.youngs_modulus_pa,
            mat.density_kg_m3,
            n,
        );
        let err = fe.freq_hz / f - 1.0;
        println!(
            "ring n = {n}: FE {:.3} Hz, thin ring {f:.3} Hz, {:+.3} %",
            fe.freq_hz,
            err * 100.0
        );
        assert!(
            err.abs() < 0.01,
            "n = {n}: FE {:.2} Hz vs ring {f:.2} Hz ({:.2} %)",
            fe.freq_hz,
            err * 100.0
        );
    }
}

/// Rigid-body modes: the free casing has exactly six modes below 1 Hz (its
/// first elastic mode is near 80 Hz); constrained casings have none.
#[test]
fn free_casing_has_exactly_six_rigid_body_modes() {
    let count = |bc| {
        let p = CasingParams {
            bc,
            ..Default::default()
        };
        let modes = CasingModel::new(&p).unwrap().modes(None).unwrap();
        modes
            .iter()
            .filter(|m| m.freq_hz.abs() < 1.0)
            .map(|m| m.multiplicity)
            .sum::<usize>()
    };
    assert_eq!(count(BoundaryCondition::Free), 6);
    assert_eq!(count(BoundaryCondition::ClampedFree), 0);
    assert_eq!(count(BoundaryCondition::ClampedClamped), 0);
}

/// Check of the reference itself: as L → ∞ the Sanders (m = 1, n) bending
/// frequency tends to the inextensional plane-strain ring,
/// ω² = D n²(n²−1)² / (ρt R⁴ (n²+1)), D = Et³/(12(1−ν²)) (Soedel ch. 5/13);
/// Donnell's shallow-shell simplification (κ_θ = −w_θθ/R²) instead tends to
/// D n⁶ / (ρt R⁴ (n²+1)), a factor n²/(n²−1) higher in frequency (4/3 at
/// n = 2), which is why it over-estimates low-n modes. 1e-4: the residual
/// extensional and L-dependent terms at L = 1000 R.
#[test]
fn sanders_reference_tends_to_plane_strain_ring() {
    let p = CasingParams::default();
    let c = Cylinder {
        length_m: 1000.0 * p.mid_surface_radius_m(),
        ..cylinder(&p)
    };
    let d = c.youngs_modulus_pa * c.thickness_m.powi(3) / (12.0 * (1.0 - c.poisson_ratio.powi(2)));
    for n in 2..=6 {
        let nf = n as f64;
        let w2 = d * nf * nf * (nf * nf - 1.0).powi(2)
            / (c.density_kg_m3 * c.thickness_m * c.radius_m.powi(4) * (nf * nf + 1.0));
        let ring = w2.sqrt() / (2.0 * std::f64::consts::PI);
        let sanders = ss_cylinder_frequencies_hz(&c, 1, n, ShellTheory::Sanders)[0];
        assert!(
            (sanders / ring - 1.0).abs() < 1e-4,
            "n = {n}: Sanders {sanders} vs ring {ring}"
        );
        let donnell = ss_cylinder_frequencies_hz(&c, 1, n, ShellTheory::Donnell)[0];
        let donnell_limit = ring * nf * nf / (nf * nf - 1.0);
        assert!(
            (donnell / donnell_limit - 1.0).abs() < 1e-4,
            "n = {n}: Donnell {donnell} vs {donnell_limit}"
        );
    }
}

/// The closed-form cubic root finder agrees with a numerical symmetric
/// eigensolver (nalgebra) on random symmetric 3 x 3 matrices, to 1e-10 of
/// the spectral radius.
#[test]
fn cubic_eigenvalues_match_numerical_solver() {
    use rubgen::model::casing::validation::symmetric_3x3_eigenvalues;
    let mut seed = 12345_u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for _ in 0..200 {
        let upper: Vec<f64> = (0..6).map(|_| next() * 10.0).collect();
        let a = [
            [upper[0], upper[1], upper[2]],
            [upper[1], upper[3], upper[4]],
            [upper[2], upper[4], upper[5]],
        ];
        let m = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
        let mut num: Vec<f64> = m.symmetric_eigenvalues().iter().copied().collect();
        num.sort_by(f64::total_cmp);
        let ours = symmetric_3x3_eigenvalues(&a);
        let scale = num.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
        for k in 0..3 {
            assert!(
                (ours[k] - num[k]).abs() < 1e-10 * scale,
                "{ours:?} vs {num:?}"
            );
        }
    }
}
