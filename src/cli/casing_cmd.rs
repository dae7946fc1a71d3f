//! `rubgen modes --casing`: the casing's lowest modes, as a table or JSON.

use super::BadInput;
use rubgen::model::casing::params::parse_mesh_spec;
use rubgen::model::casing::{BoundaryCondition, CasingError, CasingModel, CasingParams};
use serde_json::json;

/// Casing options of `rubgen modes` (every one optional: unset means the
/// default in `rubgen::model::casing::params::defaults`).
#[derive(Debug, Clone, clap::Args)]
pub struct CasingArgs {
    /// Casing wall thickness, m (0 < t < inner radius 0.2 m).
    #[arg(
        long = "casing-thickness-m",
        value_name = "M",
        allow_negative_numbers = true
    )]
    pub casing_thickness_m: Option<f64>,
    /// Casing axial length, m (> 0).
    #[arg(
        long = "casing-length-m",
        value_name = "M",
        allow_negative_numbers = true
    )]
    pub casing_length_m: Option<f64>,
    /// End conditions: clamped-free | clamped-clamped | simply-supported | free.
    #[arg(long = "casing-bc", value_name = "BC")]
    pub casing_bc: Option<String>,
    /// Mesh as AXIALxCIRC elements, e.g. 10x64 (AXIAL 1..=1000, CIRC 8..=4096).
    #[arg(long = "casing-mesh", value_name = "AXIALxCIRC")]
    pub casing_mesh: Option<String>,
}

/// The flag a parameter error belongs to.
fn flag_of(err: &CasingError) -> &'static str {
    match err {
        CasingError::OutOfRange { name, .. } => match *name {
            "thickness_m" => "--casing-thickness-m",
            "length_m" => "--casing-length-m",
            "axial_elements" | "circumferential_elements" => "--casing-mesh",
            _ => "casing parameters",
        },
        CasingError::UnknownBoundaryCondition { .. } => "--casing-bc",
        CasingError::BadMeshSpec { .. } => "--casing-mesh",
        _ => "casing parameters",
    }
}

fn bad(err: CasingError) -> anyhow::Error {
    BadInput(format!("invalid {}: {err}", flag_of(&err))).into()
}

/// Defaults overridden by the flags, validated.
pub fn params_from_args(args: &CasingArgs) -> anyhow::Result<CasingParams> {
    let mut p = CasingParams::default();
    if let Some(t) = args.casing_thickness_m {
        p.thickness_m = t;
    }
    if let Some(l) = args.casing_length_m {
        p.length_m = l;
    }
    if let Some(bc) = &args.casing_bc {
        p.bc = bc.parse::<BoundaryCondition>().map_err(bad)?;
    }
    if let Some(mesh) = &args.casing_mesh {
        (p.axial_elements, p.circumferential_elements) = parse_mesh_spec(mesh).map_err(bad)?;
    }
    p.validate().map_err(bad)?;
    Ok(p)
}

/// Print the casing's lowest modes (frequency, m, n) as a table, or as JSON
/// `{"casing_modes": [{freq_hz, m, n, ...}], "casing": {...}, "mesh": {...}}`.
pub fn run(args: &CasingArgs, count: usize, json: bool) -> anyhow::Result<()> {
    let p = params_from_args(args)?;
    let model = CasingModel::new(&p).map_err(bad)?;
    let mut modes = model.modes(None)?;
    modes.truncate(count);
    let mesh = &model.mesh;
    if json {
        let out = json!({
            "casing_modes": modes,
            "casing": p,
            "mesh": {
                "axial_elements": mesh.n_axial,
                "circumferential_elements": mesh.n_circ,
                "nodes": mesh.n_circ * mesh.nodes_per_line(),
                "dofs": mesh.total_dofs(),
                "mid_surface_radius_m": mesh.radius_m,
                "ring_node_index": mesh.ring_node,
                "ring_axial_position_m": mesh.ring_axial_position_m(),
            },
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(());
    }
    println!(
        "casing: {}, t = {} m, L = {} m, R_inner = {} m, mesh {}x{} ({} DOF), rub ring at z = {:.4} m",
        p.bc,
        p.thickness_m,
        p.length_m,
        p.inner_radius_m,
        mesh.n_axial,
        mesh.n_circ,
        mesh.total_dofs(),
        mesh.ring_axial_position_m()
    );
    println!(
        "{:>4} {:>12} {:>3} {:>3} {:>5}  dominant",
        "#", "freq_hz", "m", "n", "mult"
    );
    for (i, md) in modes.iter().enumerate() {
        println!(
            "{:>4} {:>12.3} {:>3} {:>3} {:>5}  {}",
            i + 1,
            md.freq_hz,
            md.m,
            md.n,
            md.multiplicity,
            md.dominant.as_str()
        );
    }
    Ok(())
}
