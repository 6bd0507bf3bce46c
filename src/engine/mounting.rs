//! Sensor mounting (misalignment) errors: eq. (8), (23) and (26) of the paper.
//!
//! A triad of gyros (or accelerometers) is calibrated against the orthogonal body frame `b`;
//! what calibration leaves behind is the small-angle matrix `dC` of eq. (8). Its row `i` belongs
//! to the sensor on body axis `i`, so `eta_ij` tilts that sensor's axis toward body axis `j`.

use nalgebra::{Matrix3, Vector3};

/// Re-exported from its home, [`super::units`], for the code that reads it with the angles.
pub use super::units::ARCSEC_PER_RAD;

/// One of the six mounting angles `eta_ij` of eq. (8): the sensor on body axis `i` tilted
/// toward body axis `j`. The one list of the six, for every table, control and report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MountingAngle {
    /// `eta_xy`.
    Xy,
    /// `eta_xz`.
    Xz,
    /// `eta_yx`.
    Yx,
    /// `eta_yz`.
    Yz,
    /// `eta_zx`.
    Zx,
    /// `eta_zy`.
    Zy,
}

impl MountingAngle {
    /// The six, in the order of eq. (8)'s rows and of the scenario files.
    pub const ALL: [MountingAngle; 6] = [
        MountingAngle::Xy,
        MountingAngle::Xz,
        MountingAngle::Yx,
        MountingAngle::Yz,
        MountingAngle::Zx,
        MountingAngle::Zy,
    ];

    /// The two-letter key of the scenario files (`"xy"`, ...).
    pub const fn key(self) -> &'static str {
        match self {
            MountingAngle::Xy => "xy",
            MountingAngle::Xz => "xz",
            MountingAngle::Yx => "yx",
            MountingAngle::Yz => "yz",
            MountingAngle::Zx => "zx",
            MountingAngle::Zy => "zy",
        }
    }

    /// What the angle means, in words, for tooltips ("on body x tilted toward body y").
    pub fn meaning(self) -> &'static str {
        match self {
            MountingAngle::Xy => "on body x tilted toward body y",
            MountingAngle::Xz => "on body x tilted toward body z",
            MountingAngle::Yx => "on body y tilted toward body x",
            MountingAngle::Yz => "on body y tilted toward body z",
            MountingAngle::Zx => "on body z tilted toward body x",
            MountingAngle::Zy => "on body z tilted toward body y",
        }
    }

    /// The angle's place in [`MountingAngle::ALL`] (and in the scenario file's table).
    pub fn index(self) -> usize {
        // The declaration order is the order of ALL.
        self as usize
    }

    /// This angle's entry of `six` given in the order of [`MountingAngle::ALL`]: the one place
    /// that ties the six angles to their places, for every set of the six (radians, the file's
    /// arcseconds, or references to change them).
    pub fn pick<T>(self, six: [T; 6]) -> T {
        let [xy, xz, yx, yz, zx, zy] = six;
        match self {
            MountingAngle::Xy => xy,
            MountingAngle::Xz => xz,
            MountingAngle::Yx => yx,
            MountingAngle::Yz => yz,
            MountingAngle::Zx => zx,
            MountingAngle::Zy => zy,
        }
    }

    /// The row of `dC` in eq. (8) the angle sits in: the sensor's axis (`"x"`, `"y"`, `"z"`).
    pub fn row(self) -> &'static str {
        &self.key()[..1]
    }
}

/// The six mounting angles `eta_ij` of eq. (8), in radians.
///
/// `xy` is `eta_xy`: the sensor on body x tilted toward body y, and so on.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MountingAngles {
    /// `eta_xy`, rad.
    pub xy: f64,
    /// `eta_xz`, rad.
    pub xz: f64,
    /// `eta_yx`, rad.
    pub yx: f64,
    /// `eta_yz`, rad.
    pub yz: f64,
    /// `eta_zx`, rad.
    pub zx: f64,
    /// `eta_zy`, rad.
    pub zy: f64,
}

impl MountingAngles {
    /// Angles given in arcseconds, in the order `xy, xz, yx, yz, zx, zy`.
    pub fn from_arcsec(xy: f64, xz: f64, yx: f64, yz: f64, zx: f64, zy: f64) -> Self {
        let r = super::units::arcsec_to_rad(1.0);
        Self {
            xy: xy * r,
            xz: xz * r,
            yx: yx * r,
            yz: yz * r,
            zx: zx * r,
            zy: zy * r,
        }
    }

    /// The orthogonal mounting error of eq. (23): the whole triad turned rigidly by a small angle,
    /// so only three angles are free: `eta_yz = eta_xz`, `eta_xy = eta_zy`, `eta_zx = eta_yx`.
    pub fn orthogonal(eta_xz: f64, eta_xy: f64, eta_yx: f64) -> Self {
        Self {
            xy: eta_xy,
            xz: eta_xz,
            yx: eta_yx,
            yz: eta_xz,
            zx: eta_yx,
            zy: eta_xy,
        }
    }

    /// One angle, rad.
    pub fn get(&self, angle: MountingAngle) -> f64 {
        angle.pick(self.to_array())
    }

    /// One angle to change, rad.
    pub fn get_mut(&mut self, angle: MountingAngle) -> &mut f64 {
        angle.pick([
            &mut self.xy,
            &mut self.xz,
            &mut self.yx,
            &mut self.yz,
            &mut self.zx,
            &mut self.zy,
        ])
    }

    /// The angles as `[xy, xz, yx, yz, zx, zy]`, rad.
    pub fn to_array(self) -> [f64; 6] {
        [self.xy, self.xz, self.yx, self.yz, self.zx, self.zy]
    }

    /// The mounting error matrix `dC` of eq. (8), with row 3 as corrected in `docs/model.md`
    /// (`-eta_zy`, not the print's `-eta_xy`). The sensed rate error is `dC w_ib^b` (eq. 13).
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            0.0, -self.xz, self.xy, //
            self.yz, 0.0, -self.yx, //
            -self.zy, self.zx, 0.0,
        )
    }
}

/// The split of eq. (26): `dC = orthogonal + skew`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MountingSplit {
    /// The antisymmetric part: a rigid small rotation of the whole triad (orthogonal mounting
    /// error), which a suitable dual-axis scheme cancels.
    pub orthogonal: Matrix3<f64>,
    /// The symmetric part: the sensing axes are not mutually orthogonal (skew mounting error),
    /// which no rotation relative to the local level frame cancels.
    pub skew: Matrix3<f64>,
}

impl MountingSplit {
    /// The small rotation vector `v` (rad, body frame) with `orthogonal = [v x]`.
    pub fn orthogonal_rotation_rad(&self) -> Vector3<f64> {
        Vector3::new(
            self.orthogonal[(2, 1)],
            self.orthogonal[(0, 2)],
            self.orthogonal[(1, 0)],
        )
    }

    /// The three independent skew angles `[s_xy, s_xz, s_yz]` (rad): the symmetric part's
    /// off-diagonal elements (1,2), (1,3), (2,3).
    pub fn skew_rad(&self) -> Vector3<f64> {
        Vector3::new(self.skew[(0, 1)], self.skew[(0, 2)], self.skew[(1, 2)])
    }
}

/// Splits a mounting matrix into its orthogonal (antisymmetric) and skew (symmetric) parts,
/// eq. (26).
pub fn split_orthogonal_skew(dc: &Matrix3<f64>) -> MountingSplit {
    MountingSplit {
        orthogonal: (dc - dc.transpose()) * 0.5,
        skew: (dc + dc.transpose()) * 0.5,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn eq8_layout_rows_are_the_sensors_on_each_axis() {
        let eta = MountingAngles {
            xy: 1.0,
            xz: 2.0,
            yx: 3.0,
            yz: 4.0,
            zx: 5.0,
            zy: 6.0,
        };
        let dc = eta.matrix();
        assert_eq!(
            dc,
            Matrix3::new(0.0, -2.0, 1.0, 4.0, 0.0, -3.0, -6.0, 5.0, 0.0)
        );
    }

    #[test]
    fn eq26_split_matches_the_printed_halves() {
        let eta = MountingAngles::from_arcsec(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        let split = split_orthogonal_skew(&eta.matrix());
        assert_relative_eq!(split.orthogonal + split.skew, eta.matrix(), epsilon = 1e-18);
        assert_relative_eq!(split.orthogonal[(0, 1)], -(eta.yz + eta.xz) / 2.0);
        assert_relative_eq!(split.orthogonal[(0, 2)], (eta.xy + eta.zy) / 2.0);
        assert_relative_eq!(split.orthogonal[(1, 2)], -(eta.zx + eta.yx) / 2.0);
        assert_relative_eq!(split.skew[(0, 1)], (eta.yz - eta.xz) / 2.0);
        assert_relative_eq!(split.skew[(0, 2)], (eta.xy - eta.zy) / 2.0);
        assert_relative_eq!(split.skew[(1, 2)], (eta.zx - eta.yx) / 2.0);
        assert_eq!(split.skew.diagonal(), Vector3::zeros());
    }

    #[test]
    fn the_six_angles_are_listed_in_their_index_order() {
        for (i, a) in MountingAngle::ALL.iter().enumerate() {
            assert_eq!(a.index(), i);
        }
        assert_eq!(MountingAngle::Zx.key(), "zx");
        assert_eq!(MountingAngle::Zx.row(), "z");
    }

    #[test]
    fn each_angle_is_read_and_changed_in_its_own_place() {
        let mut eta = MountingAngles::default();
        for (i, a) in MountingAngle::ALL.into_iter().enumerate() {
            assert_eq!(a.pick(MountingAngle::ALL), a);
            *eta.get_mut(a) = i as f64 + 1.0;
            assert_eq!(eta.get(a), i as f64 + 1.0);
        }
        assert_eq!(eta.to_array(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    }

    #[test]
    fn eq23_orthogonal_case_has_no_skew_part() {
        let eta = MountingAngles::orthogonal(1e-5, -2e-5, 3e-5);
        let split = split_orthogonal_skew(&eta.matrix());
        assert_eq!(split.skew, Matrix3::zeros());
        assert_relative_eq!(
            split.orthogonal_rotation_rad(),
            Vector3::new(3e-5, -2e-5, 1e-5)
        );
    }
}
