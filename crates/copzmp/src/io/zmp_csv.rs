//! The CSV output of `copzmp zmp`: a ZMP series of [`crate::algorithms::zmp_series`], one row
//! per sample (columns in `docs/formats.md`, "ZMP output").

use std::io::{self, Write};

use crate::algorithms::zmp_series::ZmpSample;

/// Header of the ZMP CSV written by [`write_zmp_csv`].
pub const ZMP_CSV_HEADER: &str = "time,mass,com.x,com.y,com.z,com_acc.x,com_acc.y,com_acc.z,\
dhg.x,dhg.y,dhg.z,zmp.x,zmp.y,zmp.z,status";

/// Writes a ZMP series as CSV: [`ZMP_CSV_HEADER`], then one row per sample. Numbers are written
/// in Rust's shortest round-trip form (reading them back gives the same `f64`). `status` is `ok`
/// or the [`Undefined::code`](crate::balance::Undefined::code) of the sample, whose ZMP cells are then empty (never NaN).
///
/// ```
/// use copzmp::algorithms::zmp_series::{at_rest, ZmpOptions, ZmpSample};
/// use copzmp::io::zmp_csv::write_zmp_csv;
/// use copzmp::spatial::{Point3, Vec3};
/// let mut c = at_rest(1.0, Point3::new(0.0, 0.0, 1.0));
/// c.com_acceleration = Vec3::new(0.0, 0.0, -9.81); // free fall
/// let mut out = Vec::new();
/// write_zmp_csv(&mut out, &[ZmpSample::new(0.5, c, &ZmpOptions::default())]).unwrap();
/// let text = String::from_utf8(out).unwrap();
/// assert_eq!(text.lines().nth(1).unwrap(), "0.5,1,0,0,1,0,0,-9.81,0,0,0,,,,no_contact");
/// ```
pub fn write_zmp_csv<W: Write>(w: &mut W, samples: &[ZmpSample]) -> io::Result<()> {
    writeln!(w, "{ZMP_CSV_HEADER}")?;
    for s in samples {
        let c = &s.centroidal;
        write!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},",
            s.time,
            c.mass,
            c.com.x,
            c.com.y,
            c.com.z,
            c.com_acceleration.x,
            c.com_acceleration.y,
            c.com_acceleration.z,
            c.angular_momentum_rate.x,
            c.angular_momentum_rate.y,
            c.angular_momentum_rate.z
        )?;
        match &s.zmp {
            Ok(z) => writeln!(w, "{},{},{},ok", z.point.x, z.point.y, z.point.z)?,
            Err(u) => writeln!(w, ",,,{}", u.code())?,
        }
    }
    Ok(())
}
