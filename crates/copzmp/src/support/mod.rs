//! Support regions: the support polygon and stability margin (Section III-C of Sardain &
//! Bessonnet, 2004), frictional contact surfaces and their contact wrench cone, and the ZMP
//! support areas of non-coplanar contacts (Caron, Pham & Nakamura, IEEE T-RO 2017) on a plane of
//! any orientation. See `docs/support.md`.
//!
//! The support polygon and margins are allocation-free (fixed capacity
//! [`MAX_POLYGON_VERTICES`]); the ZMP support areas solve linear programs (Clarabel) and
//! allocate, except the exact pendular area of [`PendularAreaSolver`] (warm-started simplex,
//! allocation-free: the per-sample path).

mod contact_surface;
mod exact_area;
mod polygon;
mod svg;
mod usage;
mod zmp_area;

pub use contact_surface::{
    ContactSurface, ContactSurfaceError, FrictionPyramid, WrenchGenerator, MAX_CONTACT_VERTICES,
};
pub use exact_area::{PendularAreaSolver, EXACT_GAIN};
pub use polygon::{
    support_polygon_of_contacts, Margin, PlaneFrame, Point2, PolygonError, SupportPolygon, Vec2,
    MAX_POLYGON_VERTICES,
};
pub use svg::{svg_drawing, SvgLayer, SvgMarker};
pub use usage::{
    contact_usage, friction_usage, ContactUsage, ContactWrenchCone, UsageError, MAX_CWC_GENERATORS,
};
pub use zmp_area::{
    com_above_stance, default_plane, full_zmp_support_area, zmp_support_area, zmp_support_margin,
    SupportMargin, ZmpArea, ZmpAreaError, ZmpAreaSettings, DEFAULT_AREA_TOLERANCE, DEFAULT_MAX_LPS,
    MAX_GENERATORS,
};
