//! Reading and writing files: CSV tables, C3D, trial files. Every reader names the file, line,
//! column or key of what it rejects, and bounds what it allocates by the size of the input.

pub mod atomic;
pub mod c3d;
pub mod motion;
pub mod segments;
pub mod stance;
pub mod table;
pub mod trial;
pub mod zmp_csv;
