//! The rotor: Timoshenko shaft elements, rigid disks, linear bearings, the
//! optional pedestals and frame they stand on, and their assembly into the
//! global M, C, G, K matrices.
//!
//! ```
//! use rubgen::model::rotor::Rotor;
//! let rotor = Rotor::paper_default();
//! let m = rotor.matrices();
//! assert_eq!(m.size(), 4 * rotor.node_count()); // 5 nodes x 4 DOF
//! ```

mod assembly;
mod bearing;
pub mod default_rotor;
mod description;
mod disk;
mod error;
pub mod foundation;
mod shaft_element;
pub mod structural_damping;

pub use assembly::{DOFS_PER_NODE, RotorMatrices};
pub use bearing::Bearing;
pub use description::{Dof, ElementSpec, Rotor, Support};
pub use disk::Disk;
pub use error::RotorError;
pub use foundation::{Mount, SupportMass};
pub use shaft_element::{ElementMatrix, ShaftElement, ShaftMatrices};
pub use structural_damping::StructuralDamping;
