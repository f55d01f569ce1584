//! Options of the URDF reader (`io::urdf`); plain data, so the model floor stays free of
//! parsing.

use super::BaseJoint;

/// Options of the URDF loader.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub struct UrdfOptions {
    /// Floating base (default) or fixed base. A URDF whose root is a massless link (e.g.
    /// `world`) joined to the robot by a `floating` joint gets its base from that joint's child.
    pub base: BaseJoint,
    /// Refuse physically doubtful inertias (a negative principal moment, the triangle inequality
    /// broken; see [`super::BodyInertia::physical_doubt`]) instead of loading them with one
    /// warning per link ([`super::Model::warnings`]). The CLI's `--strict-inertia`, the trial
    /// key `model.strict_inertia`.
    pub strict_inertia: bool,
}

impl UrdfOptions {
    /// Options with the given base joint.
    ///
    /// ```
    /// use copzmp::model::{BaseJoint, UrdfOptions};
    /// assert_eq!(UrdfOptions::with_base(BaseJoint::Fixed).base, BaseJoint::Fixed);
    /// ```
    pub fn with_base(base: BaseJoint) -> Self {
        Self {
            base,
            ..Self::default()
        }
    }

    /// The same options, refusing doubtful inertias when `strict`.
    ///
    /// ```
    /// use copzmp::model::UrdfOptions;
    /// assert!(UrdfOptions::default().strict_inertia(true).strict_inertia);
    /// ```
    pub fn strict_inertia(mut self, strict: bool) -> Self {
        self.strict_inertia = strict;
        self
    }
}
