//! Reading and writing files: CSV tables, C3D, ROS 2 MCAP bags, trial files, URDF models. Every reader names the file, line,
//! column or key of what it rejects, and bounds what it allocates by the size of the input.

pub mod atomic;
pub mod c3d;
pub mod cdr;
pub mod lowpass;
pub mod mcap;
pub mod mesh;
pub mod mjcf;
pub mod motion;
pub mod opensim;
pub mod robot;
pub mod segments;
pub mod stance;
pub mod table;
pub mod trial;
pub mod urdf;
pub mod zmp_csv;

/// `text` from an input file as it may be printed in a message: control characters (newlines,
/// escape sequences a terminal would obey) and backticks (which delimit names in messages)
/// become `\u{..}` escapes; everything else is kept.
///
/// ```
/// assert_eq!(copzmp::io::escaped("l_foot"), "l_foot");
/// assert_eq!(copzmp::io::escaped("\u{1b}[31mred`"), "\\u{1b}[31mred\\u{60}");
/// ```
pub fn escaped(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() || c == '`' {
            out.extend(c.escape_unicode());
        } else {
            out.push(c);
        }
    }
    out
}
