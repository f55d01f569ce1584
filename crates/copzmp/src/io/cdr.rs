//! CDR decoding of the fixed ROS 2 message types copzmp reads from MCAP bags
//! ([`crate::io::mcap`]), without a ROS installation.
//!
//! ROS 2 serialises messages as OMG CDR (XCDR version 1, "plain CDR", as rmw_fastrtps and
//! rmw_cyclonedds write it): a 4-byte encapsulation header (`00 01` little endian or `00 00` big
//! endian, then two option bytes), then the fields in declaration order, each primitive aligned
//! to its own size **counted from the end of the header**; a string is a `uint32` length that
//! includes the terminating NUL, then the bytes and the NUL; a sequence is a `uint32` count then
//! its elements; a fixed array (`float64[36]`) has no count. (OMG, *DDS-XTypes* 1.3, §7.4.1
//! "Extended CDR representation (encoding version 1)"; the message layouts are those of the ROS 2
//! `common_interfaces` `.msg` files, repeated field by field in each decoder below.)
//!
//! Every read is bounds-checked: a payload that does not fit is a [`CdrError`] with the byte
//! offset and the field, never a panic. The decoders borrow from the payload (names and frame
//! ids are `&str` into it) and allocate nothing except [`decode_joint_state`], which reuses the
//! caller's buffers.

use core::fmt;

/// Most elements a decoded sequence may claim: far above any robot (a JointState of 10 000
/// joints), low enough that a hostile count is refused before anything is reserved.
pub const MAX_SEQUENCE_LEN: usize = 10_000;

/// Why a CDR payload could not be decoded. The offset counts from the start of the payload
/// (encapsulation header included).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum CdrError {
    /// The payload is shorter than the 4-byte encapsulation header.
    #[error("payload of {len} bytes is shorter than the 4-byte CDR header")]
    NoHeader {
        /// Payload length, bytes.
        len: usize,
    },
    /// An encapsulation other than plain CDR (little or big endian).
    #[error("unsupported CDR encapsulation {0:#06x} (expected 0x0000 CDR_BE or 0x0001 CDR_LE)")]
    Encapsulation(u16),
    /// The payload ends inside a field.
    #[error("payload ends at byte {len} inside field `{field}` (needs {needed} bytes at offset {offset})")]
    Truncated {
        /// The field being read.
        field: &'static str,
        /// Its offset, bytes.
        offset: usize,
        /// Bytes it needs.
        needed: usize,
        /// Payload length, bytes.
        len: usize,
    },
    /// A string without its terminating NUL, of length 0, or not UTF-8.
    #[error("field `{field}` at offset {offset}: {problem}")]
    BadString {
        /// The field being read.
        field: &'static str,
        /// Its offset, bytes.
        offset: usize,
        /// What is wrong.
        problem: &'static str,
    },
    /// A sequence longer than [`MAX_SEQUENCE_LEN`] or than the rest of the payload allows.
    #[error("field `{field}` at offset {offset} claims {count} elements (at most {max})")]
    SequenceTooLong {
        /// The field being read.
        field: &'static str,
        /// Its offset, bytes.
        offset: usize,
        /// The claimed count.
        count: u64,
        /// The most it could hold.
        max: usize,
    },
    /// Two parallel sequences of a message differ in length (a JointState with 12 names and 11
    /// positions).
    #[error("`{field}` has {found} elements, `name` has {expected}")]
    LengthMismatch {
        /// The sequence at fault.
        field: &'static str,
        /// Its length.
        found: usize,
        /// The length of `name`.
        expected: usize,
    },
}

/// A cursor over one CDR payload (see the [module docs](self)).
#[derive(Clone)]
pub struct CdrReader<'a> {
    data: &'a [u8],
    /// Absolute offset in `data` (alignment is relative to offset 4).
    pos: usize,
    little_endian: bool,
}

impl fmt::Debug for CdrReader<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("CdrReader")
            .field("len", &self.data.len())
            .field("pos", &self.pos)
            .field("little_endian", &self.little_endian)
            .finish()
    }
}

const HEADER: usize = 4;

impl<'a> CdrReader<'a> {
    /// Checks the encapsulation header and positions the cursor after it.
    ///
    /// ```
    /// use copzmp::io::cdr::CdrReader;
    /// let mut r = CdrReader::new(&[0, 1, 0, 0, 7, 0, 0, 0]).unwrap();
    /// assert_eq!(r.u32("x").unwrap(), 7);
    /// assert!(CdrReader::new(&[0, 1]).is_err());
    /// ```
    pub fn new(data: &'a [u8]) -> Result<Self, CdrError> {
        if data.len() < HEADER {
            return Err(CdrError::NoHeader { len: data.len() });
        }
        let kind = u16::from_be_bytes([data[0], data[1]]);
        let little_endian = match kind {
            0x0001 => true,
            0x0000 => false,
            other => return Err(CdrError::Encapsulation(other)),
        };
        Ok(Self {
            data,
            pos: HEADER,
            little_endian,
        })
    }

    /// Byte offset of the cursor from the start of the payload.
    pub fn offset(&self) -> usize {
        self.pos
    }

    fn take<const N: usize>(&mut self, field: &'static str) -> Result<[u8; N], CdrError> {
        let aligned = HEADER + (self.pos - HEADER).div_ceil(N) * N;
        let end = aligned.checked_add(N).filter(|&e| e <= self.data.len());
        let Some(end) = end else {
            return Err(CdrError::Truncated {
                field,
                offset: aligned,
                needed: N,
                len: self.data.len(),
            });
        };
        let mut out = [0u8; N];
        out.copy_from_slice(&self.data[aligned..end]);
        self.pos = end;
        Ok(out)
    }

    /// A `uint32`.
    pub fn u32(&mut self, field: &'static str) -> Result<u32, CdrError> {
        let b = self.take::<4>(field)?;
        Ok(if self.little_endian {
            u32::from_le_bytes(b)
        } else {
            u32::from_be_bytes(b)
        })
    }

    /// An `int32`.
    pub fn i32(&mut self, field: &'static str) -> Result<i32, CdrError> {
        self.u32(field).map(|u| u as i32)
    }

    /// A `float64`.
    pub fn f64(&mut self, field: &'static str) -> Result<f64, CdrError> {
        let b = self.take::<8>(field)?;
        Ok(if self.little_endian {
            f64::from_le_bytes(b)
        } else {
            f64::from_be_bytes(b)
        })
    }

    /// `N` consecutive `float64` (a fixed array or a small struct of doubles).
    pub fn f64s<const N: usize>(&mut self, field: &'static str) -> Result<[f64; N], CdrError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64(field)?;
        }
        Ok(out)
    }

    /// Skips a fixed array of `n` `float64` (covariances).
    pub fn skip_f64s(&mut self, n: usize, field: &'static str) -> Result<(), CdrError> {
        if n == 0 {
            return Ok(());
        }
        self.take::<8>(field)?;
        let rest = (n - 1) * 8;
        if self.pos + rest > self.data.len() {
            return Err(CdrError::Truncated {
                field,
                offset: self.pos,
                needed: rest,
                len: self.data.len(),
            });
        }
        self.pos += rest;
        Ok(())
    }

    /// A sequence count, checked against [`MAX_SEQUENCE_LEN`] and against the bytes left
    /// (each element needs at least `min_element_size` bytes).
    pub fn sequence_len(
        &mut self,
        min_element_size: usize,
        field: &'static str,
    ) -> Result<usize, CdrError> {
        let offset = self.pos;
        let count = self.u32(field)? as usize;
        let left = self.data.len() - self.pos;
        let max = MAX_SEQUENCE_LEN.min(left / min_element_size.max(1));
        if count > max {
            return Err(CdrError::SequenceTooLong {
                field,
                offset,
                count: count as u64,
                max,
            });
        }
        Ok(count)
    }

    /// A `string` (UTF-8, its NUL removed), borrowed from the payload.
    pub fn string(&mut self, field: &'static str) -> Result<&'a str, CdrError> {
        let range = self.string_range(field)?;
        // Checked UTF-8 by `string_range`.
        Ok(core::str::from_utf8(&self.data[range]).unwrap_or_default())
    }

    /// A `string`'s byte range in the payload (UTF-8 checked, NUL excluded).
    pub fn string_range(
        &mut self,
        field: &'static str,
    ) -> Result<core::ops::Range<usize>, CdrError> {
        let offset = self.pos;
        let len = self.u32(field)? as usize;
        let bad = |problem| CdrError::BadString {
            field,
            offset,
            problem,
        };
        if len == 0 {
            return Err(bad("length 0 (a CDR string holds at least its NUL)"));
        }
        let start = self.pos;
        let end = start
            .checked_add(len)
            .filter(|&e| e <= self.data.len())
            .ok_or(CdrError::Truncated {
                field,
                offset: start,
                needed: len,
                len: self.data.len(),
            })?;
        let bytes = &self.data[start..end];
        if bytes[len - 1] != 0 {
            return Err(bad("no terminating NUL"));
        }
        core::str::from_utf8(&bytes[..len - 1]).map_err(|_| bad("not UTF-8"))?;
        self.pos = end;
        Ok(start..end - 1)
    }

    /// A sequence of `float64` appended to `out` (cleared first).
    pub fn f64_sequence(
        &mut self,
        field: &'static str,
        out: &mut Vec<f64>,
    ) -> Result<(), CdrError> {
        out.clear();
        let n = self.sequence_len(8, field)?;
        out.reserve(n);
        for _ in 0..n {
            out.push(self.f64(field)?);
        }
        Ok(())
    }
}

/// `builtin_interfaces/msg/Time` as nanoseconds since the epoch (or since the clock's start).
pub type Nanoseconds = i64;

/// `std_msgs/msg/Header`: `builtin_interfaces/Time stamp` (`int32 sec`, `uint32 nanosec`),
/// `string frame_id`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Header<'a> {
    /// `stamp`, ns.
    pub stamp: Nanoseconds,
    /// `frame_id`.
    pub frame_id: &'a str,
}

fn header<'a>(r: &mut CdrReader<'a>) -> Result<Header<'a>, CdrError> {
    let sec = r.i32("header.stamp.sec")?;
    let nanosec = r.u32("header.stamp.nanosec")?;
    let frame_id = r.string("header.frame_id")?;
    Ok(Header {
        stamp: i64::from(sec) * 1_000_000_000 + i64::from(nanosec),
        frame_id,
    })
}

/// `geometry_msgs/msg/Pose`: position `[x, y, z]` (m) and orientation as `[w, x, y, z]`
/// (reordered from the message's `x, y, z, w`), not normalised.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseFields {
    /// `position`, m.
    pub position: [f64; 3],
    /// `orientation`, `[w, x, y, z]`.
    pub orientation_wxyz: [f64; 4],
}

fn pose(r: &mut CdrReader<'_>, field: &'static str) -> Result<PoseFields, CdrError> {
    let position = r.f64s::<3>(field)?;
    let [x, y, z, w] = r.f64s::<4>(field)?;
    Ok(PoseFields {
        position,
        orientation_wxyz: [w, x, y, z],
    })
}

/// The JointState fields copzmp uses; `name` is filled into the caller's buffers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct JointStateHeader<'a> {
    /// The header.
    pub header: Header<'a>,
    /// Whether `velocity` had one value per name (ROS allows it empty).
    pub has_velocity: bool,
}

/// `sensor_msgs/msg/JointState`: `Header header`, `string[] name`, `float64[] position`,
/// `float64[] velocity`, `float64[] effort` (effort is not read). `names` receives the byte
/// ranges of the names in `payload` (UTF-8 checked), `position` and `velocity` the values (all
/// cleared first; `velocity` stays empty when the message has none). `position` must have one value per name, `velocity` one per name or
/// none.
///
/// ```
/// use copzmp::io::cdr::decode_joint_state;
/// // header (stamp 1 s 5 ns, frame ""), names ["a"], position [0.5], velocity [], effort []
/// let mut m = vec![0u8, 1, 0, 0, 1, 0, 0, 0, 5, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0];
/// m.extend([1, 0, 0, 0, 2, 0, 0, 0, b'a', 0, 0, 0]); // 1 name, "a\0", pad to 8
/// m.extend([1, 0, 0, 0]);                             // 1 position (already 8-aligned)
/// m.extend(0.5f64.to_le_bytes());
/// m.extend([0, 0, 0, 0, 0, 0, 0, 0]);                 // velocity [], effort []
/// let (mut n, mut p, mut v) = (Vec::new(), Vec::new(), Vec::new());
/// let h = decode_joint_state(&m, &mut n, &mut p, &mut v).unwrap();
/// assert_eq!((h.header.stamp, &m[n[0].clone()], p[0], h.has_velocity), (1_000_000_005, &b"a"[..], 0.5, false));
/// ```
pub fn decode_joint_state<'a>(
    payload: &'a [u8],
    names: &mut Vec<core::ops::Range<usize>>,
    position: &mut Vec<f64>,
    velocity: &mut Vec<f64>,
) -> Result<JointStateHeader<'a>, CdrError> {
    let mut r = CdrReader::new(payload)?;
    let header = header(&mut r)?;
    names.clear();
    let n = r.sequence_len(5, "name")?;
    names.reserve(n);
    for _ in 0..n {
        names.push(r.string_range("name")?);
    }
    r.f64_sequence("position", position)?;
    if position.len() != n {
        return Err(CdrError::LengthMismatch {
            field: "position",
            found: position.len(),
            expected: n,
        });
    }
    r.f64_sequence("velocity", velocity)?;
    if !velocity.is_empty() && velocity.len() != n {
        return Err(CdrError::LengthMismatch {
            field: "velocity",
            found: velocity.len(),
            expected: n,
        });
    }
    // `effort` follows; only its count is checked so a cut payload is still refused.
    let ne = r.sequence_len(8, "effort")?;
    r.skip_f64s(ne, "effort")?;
    Ok(JointStateHeader {
        header,
        has_velocity: !velocity.is_empty(),
    })
}

/// A pose with its header: what [`decode_pose_stamped`], [`decode_odometry`] and the transforms
/// give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StampedPose<'a> {
    /// Header (`frame_id` is the parent frame).
    pub header: Header<'a>,
    /// The child frame (`child_frame_id` of Odometry and TransformStamped; empty for
    /// PoseStamped).
    pub child_frame_id: &'a str,
    /// The pose of the child in the parent frame.
    pub pose: PoseFields,
    /// Odometry only: `twist.twist` as `[vx, vy, vz, wx, wy, wz]`, **child frame axes** (ROS
    /// REP 105: "the twist in this message should be specified in the coordinate frame given by
    /// the child_frame_id").
    pub twist_child: Option<[f64; 6]>,
}

/// `geometry_msgs/msg/PoseStamped`: `Header header`, `Pose pose` (`Point position`,
/// `Quaternion orientation` as `x, y, z, w`).
pub fn decode_pose_stamped(payload: &[u8]) -> Result<StampedPose<'_>, CdrError> {
    let mut r = CdrReader::new(payload)?;
    let header = header(&mut r)?;
    let pose = pose(&mut r, "pose")?;
    Ok(StampedPose {
        header,
        child_frame_id: "",
        pose,
        twist_child: None,
    })
}

/// `nav_msgs/msg/Odometry`: `Header header`, `string child_frame_id`, `PoseWithCovariance pose`
/// (`Pose pose`, `float64[36] covariance`), `TwistWithCovariance twist` (`Twist twist` =
/// `Vector3 linear`, `Vector3 angular`; `float64[36] covariance`).
pub fn decode_odometry(payload: &[u8]) -> Result<StampedPose<'_>, CdrError> {
    let mut r = CdrReader::new(payload)?;
    let header = header(&mut r)?;
    let child_frame_id = r.string("child_frame_id")?;
    let pose = pose(&mut r, "pose.pose")?;
    r.skip_f64s(36, "pose.covariance")?;
    let twist = r.f64s::<6>("twist.twist")?;
    r.skip_f64s(36, "twist.covariance")?;
    Ok(StampedPose {
        header,
        child_frame_id,
        pose,
        twist_child: Some(twist),
    })
}

fn transform<'a>(r: &mut CdrReader<'a>) -> Result<StampedPose<'a>, CdrError> {
    let header = header(r)?;
    let child_frame_id = r.string("child_frame_id")?;
    let pose = pose(r, "transform")?;
    Ok(StampedPose {
        header,
        child_frame_id,
        pose,
        twist_child: None,
    })
}

/// `geometry_msgs/msg/TransformStamped`: `Header header`, `string child_frame_id`,
/// `Transform transform` (`Vector3 translation`, `Quaternion rotation`).
pub fn decode_transform_stamped(payload: &[u8]) -> Result<StampedPose<'_>, CdrError> {
    let mut r = CdrReader::new(payload)?;
    transform(&mut r)
}

/// `tf2_msgs/msg/TFMessage` (`TransformStamped[] transforms`): the transform whose
/// `child_frame_id` is `child`, if the message has one (a `/tf` message carries many frames).
pub fn decode_tf_child<'a>(
    payload: &'a [u8],
    child: &str,
) -> Result<Option<StampedPose<'a>>, CdrError> {
    let mut r = CdrReader::new(payload)?;
    let n = r.sequence_len(8 + 4 + 1 + 4 + 1 + 56, "transforms")?;
    let mut found = None;
    for _ in 0..n {
        let t = transform(&mut r)?;
        if t.child_frame_id == child {
            found = Some(t);
        }
    }
    Ok(found)
}

/// `geometry_msgs/msg/WrenchStamped`: `Header header`, `Wrench wrench` (`Vector3 force` N,
/// `Vector3 torque` N·m, in `header.frame_id`). Returns `[fx, fy, fz, tx, ty, tz]`.
pub fn decode_wrench_stamped(payload: &[u8]) -> Result<(Header<'_>, [f64; 6]), CdrError> {
    let mut r = CdrReader::new(payload)?;
    let header = header(&mut r)?;
    let w = r.f64s::<6>("wrench")?;
    Ok((header, w))
}

/// `sensor_msgs/msg/Imu`, the fields copzmp keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImuFields<'a> {
    /// Header (`frame_id` is the IMU frame).
    pub header: Header<'a>,
    /// `orientation` as `[w, x, y, z]` (all zeros, or `orientation_covariance[0]` = −1, when unknown, per the
    /// message's documentation).
    pub orientation_wxyz: [f64; 4],
    /// `orientation_covariance[0]` (−1 means "no orientation").
    pub orientation_covariance_0: f64,
    /// `angular_velocity`, rad/s, IMU frame.
    pub angular_velocity: [f64; 3],
    /// `linear_acceleration`, m/s², IMU frame (proper acceleration: includes −g).
    pub linear_acceleration: [f64; 3],
}

/// `sensor_msgs/msg/Imu`: `Header header`, `Quaternion orientation`, `float64[9]
/// orientation_covariance`, `Vector3 angular_velocity`, `float64[9] angular_velocity_covariance`,
/// `Vector3 linear_acceleration`, `float64[9] linear_acceleration_covariance`.
pub fn decode_imu(payload: &[u8]) -> Result<ImuFields<'_>, CdrError> {
    let mut r = CdrReader::new(payload)?;
    let header = header(&mut r)?;
    let [x, y, z, w] = r.f64s::<4>("orientation")?;
    let cov = r.f64s::<9>("orientation_covariance")?;
    let angular_velocity = r.f64s::<3>("angular_velocity")?;
    r.skip_f64s(9, "angular_velocity_covariance")?;
    let linear_acceleration = r.f64s::<3>("linear_acceleration")?;
    r.skip_f64s(9, "linear_acceleration_covariance")?;
    Ok(ImuFields {
        header,
        orientation_wxyz: [w, x, y, z],
        orientation_covariance_0: cov[0],
        angular_velocity,
        linear_acceleration,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A minimal little-endian CDR writer for the tests (alignment from offset 4).
    struct W(Vec<u8>, bool);
    impl W {
        fn new(le: bool) -> Self {
            W(vec![0, u8::from(le), 0, 0], le)
        }
        fn align(&mut self, n: usize) {
            while (self.0.len() - 4) % n != 0 {
                self.0.push(0);
            }
        }
        fn u32(&mut self, v: u32) -> &mut Self {
            self.align(4);
            let b = if self.1 {
                v.to_le_bytes()
            } else {
                v.to_be_bytes()
            };
            self.0.extend(b);
            self
        }
        fn f64(&mut self, v: f64) -> &mut Self {
            self.align(8);
            let b = if self.1 {
                v.to_le_bytes()
            } else {
                v.to_be_bytes()
            };
            self.0.extend(b);
            self
        }
        fn string(&mut self, s: &str) -> &mut Self {
            self.u32(s.len() as u32 + 1);
            self.0.extend(s.as_bytes());
            self.0.push(0);
            self
        }
        fn header(&mut self, sec: i32, ns: u32, frame: &str) -> &mut Self {
            self.u32(sec as u32).u32(ns).string(frame)
        }
    }

    fn wrench(le: bool) -> Vec<u8> {
        let mut w = W::new(le);
        w.header(-2, 999_999_999, "l_ankle_ft");
        for v in [1.0, 2.0, 3.0, 4.0, 5.0, 6.0] {
            w.f64(v);
        }
        w.0
    }

    #[test]
    fn wrench_both_endians() {
        for le in [true, false] {
            let m = wrench(le);
            let (h, f) = decode_wrench_stamped(&m).unwrap();
            assert_eq!(h.stamp, -2_000_000_000 + 999_999_999);
            assert_eq!(h.frame_id, "l_ankle_ft");
            assert_eq!(f, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        }
    }

    #[test]
    fn every_truncation_is_an_error_not_a_panic() {
        let m = wrench(true);
        for cut in 0..m.len() {
            assert!(decode_wrench_stamped(&m[..cut]).is_err(), "cut at {cut}");
        }
    }

    #[test]
    fn odometry_and_tf() {
        let mut w = W::new(true);
        w.header(3, 0, "world").string("pelvis");
        for v in [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0] {
            w.f64(v);
        }
        for _ in 0..36 {
            w.f64(9.0);
        }
        for v in [0.1, 0.2, 0.3, 0.4, 0.5, 0.6] {
            w.f64(v);
        }
        for _ in 0..36 {
            w.f64(9.0);
        }
        let o = decode_odometry(&w.0).unwrap();
        assert_eq!(o.child_frame_id, "pelvis");
        assert_eq!(o.pose.orientation_wxyz, [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(o.twist_child, Some([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]));
        assert!(decode_odometry(&w.0[..w.0.len() - 1]).is_err());

        let mut t = W::new(true);
        t.u32(2);
        for (child, x) in [("a", 1.0), ("pelvis", 7.0)] {
            t.header(1, 0, "world").string(child);
            for v in [x, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0] {
                t.f64(v);
            }
        }
        let p = decode_tf_child(&t.0, "pelvis").unwrap().unwrap();
        assert_eq!(p.pose.position[0], 7.0);
        assert!(decode_tf_child(&t.0, "nope").unwrap().is_none());
    }

    #[test]
    fn joint_state_checks_lengths_and_counts() {
        let build = |names: &[&str], pos: &[f64], vel: &[f64]| {
            let mut w = W::new(true);
            w.header(0, 10, "");
            w.u32(names.len() as u32);
            for n in names {
                w.string(n);
            }
            w.u32(pos.len() as u32);
            for &p in pos {
                w.f64(p);
            }
            w.u32(vel.len() as u32);
            for &v in vel {
                w.f64(v);
            }
            w.u32(0);
            w.0
        };
        let (mut n, mut p, mut v) = (Vec::new(), Vec::new(), Vec::new());
        let m = build(&["a", "bb"], &[1.0, 2.0], &[3.0, 4.0]);
        let h = decode_joint_state(&m, &mut n, &mut p, &mut v).unwrap();
        assert!(h.has_velocity);
        let names: Vec<&[u8]> = n.iter().map(|r| &m[r.clone()]).collect();
        assert_eq!(
            (names, p.as_slice()),
            (vec![&b"a"[..], &b"bb"[..]], &[1.0, 2.0][..])
        );
        let m = build(&["a", "bb"], &[1.0], &[]);
        let e = decode_joint_state(&m, &mut n, &mut p, &mut v).unwrap_err();
        assert!(e.to_string().contains("`position` has 1"), "{e}");
        // A hostile count is refused before any allocation.
        let mut m = build(&["a"], &[1.0], &[]);
        m[20..24].copy_from_slice(&u32::MAX.to_le_bytes());
        let e = decode_joint_state(&m, &mut n, &mut p, &mut v).unwrap_err();
        assert!(matches!(e, CdrError::SequenceTooLong { .. }), "{e}");
    }

    #[test]
    fn bad_strings_and_encapsulation() {
        let mut m = wrench(true);
        m[1] = 3; // PL_CDR_LE: parameter lists are not plain CDR
        assert!(matches!(
            decode_wrench_stamped(&m),
            Err(CdrError::Encapsulation(3))
        ));
        let mut m = wrench(true);
        m[16 + 10] = b'x'; // overwrite the NUL of "l_ankle_ft"
        let e = decode_wrench_stamped(&m).unwrap_err();
        assert!(e.to_string().contains("NUL"), "{e}");
    }
}
