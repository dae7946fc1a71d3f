//! The rotor: Timoshenko elements against beam closed forms (V2), the default
//! rotor's modes and critical speeds (V1), rotor descriptions, the Jeffcott
//! rotor, the shaft's structural damping, pedestals and frame (V13).
//!
//! One test binary per area (linking each binary costs time on a 2-core
//! machine); each module is one former test file, named after its
//! reference case.

mod beam_closed_forms;
#[path = "../common/mod.rs"]
mod common;
mod default_modes;
mod description;
mod element_properties;
mod foundation;
mod jeffcott;
mod structural_damping;
