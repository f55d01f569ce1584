//! Numbers for people to read: the CLI summary and `report.html` give lengths in millimetres,
//! angles in degrees, forces in newtons and times in seconds, with as many digits as the value
//! needs, and never a negative zero ("−0.0000"). `summary.json` and `timeseries.csv` stay SI
//! (the units are named in `summary.json`'s `units` table).

/// `v` with `decimals` decimals, without a minus sign when it rounds to zero.
///
/// ```
/// use copzmp::analysis::readable::fixed;
/// assert_eq!(fixed(-0.00001, 3), "0.000");
/// assert_eq!(fixed(-1.25, 1), "-1.2");
/// ```
pub fn fixed(v: f64, decimals: usize) -> String {
    if !v.is_finite() {
        return "—".to_owned();
    }
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|b| b == b'0' || b == b'.') => rest.to_owned(),
        _ => s,
    }
}

/// A value shown with three significant digits (at most two decimals from 10 up, one from 100
/// up), in scientific notation below 0.001, plain `0` for zero; no negative zero.
///
/// ```
/// use copzmp::analysis::readable::significant;
/// assert_eq!(significant(123.456), "123.5");
/// assert_eq!(significant(12.345), "12.35");
/// assert_eq!(significant(1.2345), "1.23");
/// assert_eq!(significant(0.012345), "0.0123");
/// assert_eq!(significant(0.0), "0");
/// assert_eq!(significant(-0.0), "0");
/// assert_eq!(significant(2.5e-7), "2.5e-7");
/// ```
pub fn significant(v: f64) -> String {
    let a = v.abs();
    if !v.is_finite() {
        "—".to_owned()
    } else if a == 0.0 {
        "0".to_owned()
    } else if a >= 100.0 {
        fixed(v, 1)
    } else if a >= 10.0 {
        fixed(v, 2)
    } else if a >= 0.001 {
        // three significant digits: decimals = 2 - floor(log10 a)
        let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
        fixed(v, decimals)
    } else {
        let s = format!("{v:.2e}");
        match s.split_once('e') {
            Some((mantissa, exponent)) if mantissa.contains('.') => {
                format!(
                    "{}e{exponent}",
                    mantissa.trim_end_matches('0').trim_end_matches('.')
                )
            }
            _ => s,
        }
    }
}

/// A length given in metres, shown in millimetres: `"12.35 mm"`.
///
/// ```
/// use copzmp::analysis::readable::mm;
/// assert_eq!(mm(0.0123456), "12.35 mm");
/// assert_eq!(mm(-0.00000001), "-1e-5 mm");
/// assert_eq!(mm(-0.0), "0 mm");
/// ```
pub fn mm(metres: f64) -> String {
    format!("{} mm", significant(metres * 1000.0))
}

/// An angle given in radians, shown in degrees: `"3.21°"`.
///
/// ```
/// use copzmp::analysis::readable::degrees;
/// assert_eq!(degrees(std::f64::consts::FRAC_PI_2), "90.00°");
/// ```
pub fn degrees(radians: f64) -> String {
    format!("{}°", significant(radians.to_degrees()))
}

/// A force in newtons: `"362.4 N"`.
///
/// ```
/// use copzmp::analysis::readable::newtons;
/// assert_eq!(newtons(362.44), "362.4 N");
/// ```
pub fn newtons(force: f64) -> String {
    format!("{} N", significant(force))
}

/// A moment in newton-metres: `"1.25 N·m"`.
///
/// ```
/// use copzmp::analysis::readable::newton_metres;
/// assert_eq!(newton_metres(1.25), "1.25 N·m");
/// ```
pub fn newton_metres(moment: f64) -> String {
    format!("{} N·m", significant(moment))
}

/// A time in seconds, three decimals (the millisecond): `"4.445 s"`.
///
/// ```
/// use copzmp::analysis::readable::seconds;
/// assert_eq!(seconds(4.4449), "4.445 s");
/// ```
pub fn seconds(t: f64) -> String {
    format!("{} s", fixed(t, 3))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// No value, however small or negative, prints as a negative zero, and the shown number
        /// is within half a unit of its last digit of the value (relative 0.5 % for the
        /// three-significant-digit forms).
        #[test]
        fn never_negative_zero_and_close(v in prop_oneof![-1e4..1e4f64, -1e-3..1e-3f64, -1e-9..1e-9f64]) {
            let s = significant(v);
            let back: f64 = s.parse().unwrap();
            prop_assert!(back != 0.0 || !s.starts_with('-'), "{v} -> {s}");
            prop_assert!((back - v).abs() <= 0.005 * v.abs() + 1e-300, "{v} -> {s}");
            let f = fixed(v, 4);
            prop_assert!(f.parse::<f64>().unwrap() != 0.0 || !f.starts_with('-'), "{v} -> {f}");
            prop_assert!(((f.parse::<f64>().unwrap()) - v).abs() <= 0.5e-4 + 1e-12);
        }
    }
}
