//! Time histories recorded by the rub solver, one entry per time step.

/// Recorded signals, column-wise, one row per time step (sample rate 1/dt).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Disk centre x, y displacement, m.
    pub disk_x_m: Vec<f64>,
    /// Disk centre y displacement, m.
    pub disk_y_m: Vec<f64>,
    /// Disk centre x velocity, m/s.
    pub disk_vx_m_per_s: Vec<f64>,
    /// Disk centre y velocity, m/s.
    pub disk_vy_m_per_s: Vec<f64>,
    /// Casing probe displacement x (ring node for the flexible casing, the
    /// ring itself for the rigid ring), m.
    pub casing_x_m: Vec<f64>,
    /// Casing probe displacement y, m.
    pub casing_y_m: Vec<f64>,
    /// Total rub force on the disk, x, N.
    pub rub_fx_n: Vec<f64>,
    /// Total rub force on the disk, y, N.
    pub rub_fy_n: Vec<f64>,
    /// Sum of the normal contact forces, N.
    pub normal_force_n: Vec<f64>,
    /// Unbalance force, x, N.
    pub unbalance_fx_n: Vec<f64>,
    /// Unbalance force, y, N.
    pub unbalance_fy_n: Vec<f64>,
    /// Largest penetration over the contact points (negative: gap), m.
    pub penetration_m: Vec<f64>,
    /// Number of casing nodes in contact (0/1 for the rigid ring).
    pub nodes_in_contact: Vec<u32>,
    /// The frame's absolute displacement x, m (zero on rigid ground; the
    /// disk and the casing columns are then absolute as well).
    pub frame_x_m: Vec<f64>,
    /// The frame's absolute displacement y, m.
    pub frame_y_m: Vec<f64>,
    /// Absolute displacement of the first two bearings' housings (their
    /// pedestals, or the frame), x and y, m; zero on rigid ground.
    pub housing_m: [[Vec<f64>; 2]; 2],
}

/// One row of [`History`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Disk (x, y, vx, vy), relative to the frame that carries the stator
    /// (absolute on rigid ground).
    pub disk: [f64; 4],
    /// Casing probe (x, y), m, absolute: the frame's motion plus the
    /// casing's own.
    pub casing_m: [f64; 2],
    /// Rub force on the disk, N.
    pub rub_n: [f64; 2],
    /// Total normal force, N.
    pub normal_n: f64,
    /// Unbalance force, N.
    pub unbalance_n: [f64; 2],
    /// Largest penetration, m.
    pub penetration_m: f64,
    /// Nodes in contact.
    pub nodes_in_contact: u32,
    /// The frame's displacement, m.
    pub frame_m: [f64; 2],
    /// The first two bearings' housing displacements, m.
    pub housings_m: [[f64; 2]; 2],
}

impl Sample {
    /// The sample on the foundation `motion`: its frame and housing
    /// displacements recorded, and the casing probe made absolute by the
    /// frame's displacement (no change on rigid ground, `None`).
    pub fn on_foundation(mut self, motion: Option<&crate::solve::rub::FoundationMotion>) -> Self {
        let Some(m) = motion else { return self };
        self.frame_m = m.frame_m;
        self.casing_m = [
            self.casing_m[0] + m.frame_m[0],
            self.casing_m[1] + m.frame_m[1],
        ];
        self.housings_m = m.housings_m;
        self
    }
}

impl History {
    /// An empty history with room for `samples` rows in every column.
    pub fn with_capacity(samples: usize) -> Self {
        History {
            time_s: Vec::with_capacity(samples),
            disk_x_m: Vec::with_capacity(samples),
            disk_y_m: Vec::with_capacity(samples),
            disk_vx_m_per_s: Vec::with_capacity(samples),
            disk_vy_m_per_s: Vec::with_capacity(samples),
            casing_x_m: Vec::with_capacity(samples),
            casing_y_m: Vec::with_capacity(samples),
            rub_fx_n: Vec::with_capacity(samples),
            rub_fy_n: Vec::with_capacity(samples),
            normal_force_n: Vec::with_capacity(samples),
            unbalance_fx_n: Vec::with_capacity(samples),
            unbalance_fy_n: Vec::with_capacity(samples),
            penetration_m: Vec::with_capacity(samples),
            nodes_in_contact: Vec::with_capacity(samples),
            frame_x_m: Vec::with_capacity(samples),
            frame_y_m: Vec::with_capacity(samples),
            housing_m: std::array::from_fn(|_| {
                std::array::from_fn(|_| Vec::with_capacity(samples))
            }),
        }
    }

    /// Append one sample.
    pub fn push(&mut self, s: &Sample) {
        self.time_s.push(s.time_s);
        self.disk_x_m.push(s.disk[0]);
        self.disk_y_m.push(s.disk[1]);
        self.disk_vx_m_per_s.push(s.disk[2]);
        self.disk_vy_m_per_s.push(s.disk[3]);
        self.casing_x_m.push(s.casing_m[0]);
        self.casing_y_m.push(s.casing_m[1]);
        self.rub_fx_n.push(s.rub_n[0]);
        self.rub_fy_n.push(s.rub_n[1]);
        self.normal_force_n.push(s.normal_n);
        self.unbalance_fx_n.push(s.unbalance_n[0]);
        self.unbalance_fy_n.push(s.unbalance_n[1]);
        self.penetration_m.push(s.penetration_m);
        self.nodes_in_contact.push(s.nodes_in_contact);
        self.frame_x_m.push(s.frame_m[0]);
        self.frame_y_m.push(s.frame_m[1]);
        for (columns, h) in self.housing_m.iter_mut().zip(&s.housings_m) {
            columns[0].push(h[0]);
            columns[1].push(h[1]);
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }

    /// True when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }
}
