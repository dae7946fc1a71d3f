//! The linear structural models: the rotor (shaft elements, disks,
//! bearings) and the flexible cylindrical-shell casing with its reduction.
//! The rigid ring, which has no structure of its own beyond a support
//! stiffness, is a contact law and lives in [`crate::contact::rigid_ring`].

pub mod casing;
pub mod material;
pub mod rotor;

pub use material::Material;
