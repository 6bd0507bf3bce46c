//! The file's words for the engine's enums (the Earth model, the gimbal axes), for the menus and
//! for serde.

use crate::engine::earth::EarthModel;
use crate::engine::scheme::GimbalAxis;
use serde::{Deserialize, Serialize};

/// How the file format spells the engine's enums: the file's words live here, not in the
/// physics.
pub trait Spelling: Sized + Copy + 'static {
    /// Every value, in menu order.
    const ALL: &'static [Self];
    /// The word in scenario files.
    fn name(self) -> &'static str;
}

impl Spelling for EarthModel {
    const ALL: &'static [Self] = &[EarthModel::Wgs84, EarthModel::Sphere];
    fn name(self) -> &'static str {
        match self {
            EarthModel::Sphere => "sphere",
            EarthModel::Wgs84 => "wgs84",
        }
    }
}

impl Spelling for GimbalAxis {
    const ALL: &'static [Self] = &[GimbalAxis::Outer, GimbalAxis::Inner];
    fn name(self) -> &'static str {
        match self {
            GimbalAxis::Outer => "outer",
            GimbalAxis::Inner => "inner",
        }
    }
}

/// The file's spelling of [`EarthModel`] for serde.
#[derive(Serialize, Deserialize)]
#[serde(remote = "EarthModel", rename_all = "lowercase")]
pub(super) enum EarthModelSpelling {
    Sphere,
    Wgs84,
}

/// The file's spelling of [`GimbalAxis`] for serde.
#[derive(Serialize, Deserialize)]
#[serde(remote = "GimbalAxis", rename_all = "lowercase")]
pub(super) enum GimbalAxisSpelling {
    Outer,
    Inner,
}

/// An optional gimbal axis in the file's spelling (serde's `remote` does not reach into `Option`).
pub(super) mod optional_axis {
    use super::{GimbalAxis, GimbalAxisSpelling};
    use serde::{Deserialize, Deserializer};

    #[derive(Deserialize)]
    struct Wrapped(#[serde(with = "GimbalAxisSpelling")] GimbalAxis);

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<GimbalAxis>, D::Error> {
        Ok(Option::<Wrapped>::deserialize(d)?.map(|Wrapped(a)| a))
    }
}
