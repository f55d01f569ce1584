//! The parameter section: groups and parameters (C3D User Guide, "The parameter section").

use super::bytes::{Bytes, Processor};
use super::C3dError;

/// The values of a parameter, decoded in the file's number format.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    /// Type −1: characters (dimension 1 is the string length).
    Char(Vec<u8>),
    /// Type 1: bytes (read as unsigned).
    Byte(Vec<u8>),
    /// Type 2: 16-bit signed integers.
    Int(Vec<i16>),
    /// Type 4: 32-bit floats (held exactly as f64).
    Float(Vec<f64>),
}

/// One parameter: `GROUP:NAME`, its dimensions (first fastest, as stored) and values.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Group name, upper case.
    pub group: String,
    /// Parameter name, upper case.
    pub name: String,
    /// Dimensions (empty for a scalar).
    pub dimensions: Vec<usize>,
    /// Values.
    pub value: ParameterValue,
    /// Byte offset of the entry in the file.
    pub offset: u64,
    /// Description.
    pub description: String,
}

impl Parameter {
    /// Numeric values as f64 (integers and bytes converted); `None` for characters.
    ///
    /// ```
    /// use copzmp::io::c3d::{Parameter, ParameterValue};
    /// let p = Parameter { group: "G".into(), name: "P".into(), dimensions: vec![2],
    ///     value: ParameterValue::Int(vec![3, -4]), offset: 0, description: String::new() };
    /// assert_eq!(p.numbers(), Some(vec![3.0, -4.0]));
    /// ```
    pub fn numbers(&self) -> Option<Vec<f64>> {
        match &self.value {
            ParameterValue::Char(_) => None,
            ParameterValue::Byte(v) => Some(v.iter().map(|&x| x as f64).collect()),
            ParameterValue::Int(v) => Some(v.iter().map(|&x| x as f64).collect()),
            ParameterValue::Float(v) => Some(v.clone()),
        }
    }

    /// Integer values: 16-bit integers as stored (signed), bytes as unsigned, floats when integral.
    /// `None` for characters or non-integral floats.
    ///
    /// ```
    /// use copzmp::io::c3d::{Parameter, ParameterValue};
    /// let p = Parameter { group: "G".into(), name: "P".into(), dimensions: vec![],
    ///     value: ParameterValue::Float(vec![2.0]), offset: 0, description: String::new() };
    /// assert_eq!(p.integers(), Some(vec![2]));
    /// ```
    pub fn integers(&self) -> Option<Vec<i64>> {
        match &self.value {
            ParameterValue::Char(_) => None,
            ParameterValue::Byte(v) => Some(v.iter().map(|&x| x as i64).collect()),
            ParameterValue::Int(v) => Some(v.iter().map(|&x| x as i64).collect()),
            ParameterValue::Float(v) => v
                .iter()
                .map(|&x| {
                    if x.fract() == 0.0 && x.abs() < 1e15 {
                        Some(x as i64)
                    } else {
                        None
                    }
                })
                .collect(),
        }
    }

    /// Strings of a character parameter: dimension 1 is the length of each string, the others
    /// count them; trailing blanks and NULs are trimmed. `None` for numbers.
    ///
    /// ```
    /// use copzmp::io::c3d::{Parameter, ParameterValue};
    /// let p = Parameter { group: "G".into(), name: "P".into(), dimensions: vec![3, 2],
    ///     value: ParameterValue::Char(b"mm N  ".to_vec()), offset: 0, description: String::new() };
    /// assert_eq!(p.strings(), Some(vec!["mm".to_string(), "N".to_string()]));
    /// ```
    pub fn strings(&self) -> Option<Vec<String>> {
        let ParameterValue::Char(bytes) = &self.value else {
            return None;
        };
        let len = self
            .dimensions
            .first()
            .copied()
            .unwrap_or(bytes.len())
            .max(1);
        if bytes.is_empty() {
            return Some(Vec::new());
        }
        Some(
            bytes
                .chunks(len)
                .map(|c| {
                    String::from_utf8_lossy(c)
                        .trim_end_matches([' ', '\0'])
                        .trim_start()
                        .to_string()
                })
                .collect(),
        )
    }
}

/// A group of parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// Group number (positive).
    pub id: u8,
    /// Name, upper case.
    pub name: String,
    /// Description.
    pub description: String,
}

/// All groups and parameters of a file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Parameters {
    /// Groups in file order.
    pub groups: Vec<Group>,
    /// Parameters in file order.
    pub parameters: Vec<Parameter>,
}

impl Parameters {
    /// The parameter `group:name` (case-insensitive).
    ///
    /// ```
    /// use copzmp::io::c3d::Parameters;
    /// assert!(Parameters::default().get("POINT", "RATE").is_none());
    /// ```
    pub fn get(&self, group: &str, name: &str) -> Option<&Parameter> {
        self.parameters
            .iter()
            .find(|p| p.group.eq_ignore_ascii_case(group) && p.name.eq_ignore_ascii_case(name))
    }

    /// True when the group exists.
    ///
    /// ```
    /// use copzmp::io::c3d::Parameters;
    /// assert!(!Parameters::default().has_group("FORCE_PLATFORM"));
    /// ```
    pub fn has_group(&self, group: &str) -> bool {
        self.groups
            .iter()
            .any(|g| g.name.eq_ignore_ascii_case(group))
    }

    /// Numbers of `group:name`, concatenated with those of `name2`, `name3`, … (the C3D way of
    /// storing more than 255 values, e.g. `ANALOG:SCALE2`). `None` when `group:name` is absent.
    pub(crate) fn numbers_extended(
        &self,
        group: &str,
        name: &str,
    ) -> Result<Option<Vec<f64>>, C3dError> {
        let Some(first) = self.get(group, name) else {
            return Ok(None);
        };
        let mut out = first.numbers().ok_or_else(|| {
            C3dError::bad_param(group, name, "expected numbers, found characters")
        })?;
        for k in 2.. {
            let n = format!("{name}{k}");
            let Some(p) = self.get(group, &n) else { break };
            out.extend(p.numbers().ok_or_else(|| {
                C3dError::bad_param(group, &n, "expected numbers, found characters")
            })?);
        }
        Ok(Some(out))
    }

    /// Strings of `group:name`, extended like [`Parameters::numbers_extended`].
    pub(crate) fn strings_extended(&self, group: &str, name: &str) -> Option<Vec<String>> {
        let mut out = self.get(group, name)?.strings()?;
        for k in 2.. {
            let Some(p) = self.get(group, &format!("{name}{k}")) else {
                break;
            };
            out.extend(p.strings().unwrap_or_default());
        }
        Some(out)
    }

    /// The first integer of `group:name`.
    pub(crate) fn integer(&self, group: &str, name: &str) -> Result<Option<i64>, C3dError> {
        let Some(p) = self.get(group, name) else {
            return Ok(None);
        };
        let v = p
            .integers()
            .ok_or_else(|| C3dError::bad_param(group, name, "expected an integer"))?;
        Ok(v.first().copied())
    }

    /// The first number of `group:name`.
    pub(crate) fn number(&self, group: &str, name: &str) -> Result<Option<f64>, C3dError> {
        let Some(p) = self.get(group, name) else {
            return Ok(None);
        };
        let v = p
            .numbers()
            .ok_or_else(|| C3dError::bad_param(group, name, "expected a number"))?;
        Ok(v.first().copied())
    }
}

fn entry_err(entry: &str, offset: u64, reason: impl Into<String>) -> C3dError {
    C3dError::BadEntry {
        entry: crate::io::escaped(entry),
        offset,
        reason: reason.into(),
    }
}

/// Reads the parameter section `[start, end)` (bytes) of `bytes`. Every length is checked against
/// the section before it is read or allocated.
pub(crate) fn read_parameters(
    bytes: Bytes<'_>,
    start: u64,
    end: u64,
    processor: Processor,
) -> Result<Parameters, C3dError> {
    let section = bytes.slice(start, end - start, "parameter section")?;
    let at = |pos: u64| -> Option<u8> { section.get((pos - start) as usize).copied() };
    let mut groups = Vec::new();
    let mut raw_params: Vec<(i8, Parameter)> = Vec::new();
    let mut pos = start + 4;
    loop {
        if pos + 2 > end {
            break; // the section ends without a terminating entry: accept what was read
        }
        let (Some(nchars), Some(id)) = (at(pos), at(pos + 1)) else {
            break;
        };
        let nchars = nchars as i8;
        let id = id as i8;
        if nchars == 0 || id == 0 {
            break;
        }
        let name_len = nchars.unsigned_abs() as u64;
        let name_start = pos + 2;
        let offset_pos = name_start + name_len;
        if offset_pos + 2 > end {
            return Err(entry_err(
                "?",
                pos,
                "name runs past the end of the parameter section",
            ));
        }
        let name_bytes = &section[(name_start - start) as usize..(offset_pos - start) as usize];
        let name = String::from_utf8_lossy(name_bytes)
            .trim()
            .to_ascii_uppercase();
        let next = processor.i16([
            section[(offset_pos - start) as usize],
            section[(offset_pos - start + 1) as usize],
        ]);
        if next < 0 {
            return Err(entry_err(
                &name,
                pos,
                format!("negative offset {next} to the next entry"),
            ));
        }
        let next_pos = if next == 0 {
            end
        } else {
            offset_pos + next as u64
        };
        if next_pos > end {
            return Err(entry_err(
                &name,
                pos,
                format!(
                    "offset to the next entry points to byte {next_pos}, past the end of the parameter section at {end}"
                ),
            ));
        }
        // The entry's own bytes are [offset_pos + 2, limit).
        let limit = if next == 0 { end } else { next_pos };
        let mut p = offset_pos + 2;
        let mut take = |n: u64, what: &str| -> Result<&[u8], C3dError> {
            if p + n > limit {
                return Err(entry_err(
                    &name,
                    pos,
                    format!(
                        "{what} ({n} bytes at offset {p}) runs past the entry's end at {limit}"
                    ),
                ));
            }
            let s = &section[(p - start) as usize..(p + n - start) as usize];
            p += n;
            Ok(s)
        };
        if id < 0 {
            let dlen = take(1, "description length")
                .map(|s| s[0] as u64)
                .unwrap_or(0);
            let description = take(dlen, "description")
                .map(|s| String::from_utf8_lossy(s).trim().to_string())
                .unwrap_or_default();
            groups.push(Group {
                id: id.unsigned_abs(),
                name,
                description,
            });
        } else {
            let kind = take(1, "data type")?[0] as i8;
            let ndims = take(1, "number of dimensions")?[0] as usize;
            if ndims > 7 {
                return Err(entry_err(
                    &name,
                    pos,
                    format!("{ndims} dimensions (at most 7)"),
                ));
            }
            let dims: Vec<usize> = take(ndims as u64, "dimensions")?
                .iter()
                .map(|&d| d as usize)
                .collect();
            let count = dims.iter().product::<usize>(); // ≤ 255^7 < 2^56: no overflow
            let size = match kind {
                -1 | 1 => 1u64,
                2 => 2,
                4 => 4,
                _ => return Err(entry_err(&name, pos, format!("unknown data type {kind}"))),
            };
            let nbytes = (count as u64).saturating_mul(size);
            let data = take(nbytes, "data")?; // bounded by the entry before any allocation
            let value = match kind {
                -1 => ParameterValue::Char(data.to_vec()),
                1 => ParameterValue::Byte(data.to_vec()),
                2 => ParameterValue::Int(
                    data.chunks_exact(2)
                        .map(|c| processor.i16([c[0], c[1]]))
                        .collect(),
                ),
                _ => ParameterValue::Float(
                    data.chunks_exact(4)
                        .map(|c| processor.f32([c[0], c[1], c[2], c[3]]))
                        .collect(),
                ),
            };
            let dlen = take(1, "description length")
                .map(|s| s[0] as u64)
                .unwrap_or(0);
            let description = take(dlen, "description")
                .map(|s| String::from_utf8_lossy(s).trim().to_string())
                .unwrap_or_default();
            raw_params.push((
                id,
                Parameter {
                    group: String::new(),
                    name,
                    dimensions: dims,
                    value,
                    offset: pos,
                    description,
                },
            ));
        }
        if next == 0 {
            break;
        }
        pos = next_pos; // strictly increasing: next ≥ 1 and offset_pos > pos
    }
    let parameters = raw_params
        .into_iter()
        .map(|(id, mut p)| {
            p.group = groups
                .iter()
                .find(|g| g.id == id as u8)
                .map(|g| g.name.clone())
                .unwrap_or_else(|| format!("#{id}"));
            p
        })
        .collect();
    Ok(Parameters { groups, parameters })
}
