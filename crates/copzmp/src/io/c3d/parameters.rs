//! The parameter section: groups and parameters (C3D User Guide, "The parameter section").

use super::bytes::{Bytes, Processor};
use super::{C3dError, C3dWarning};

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

/// The decoded content of one entry (group or parameter).
enum Content {
    Group(Group),
    Parameter(i8, Parameter),
}

/// One entry read from `[pos, limit)` of the section: its name, the stored offset to the next
/// entry (and where it sits), where its own bytes end, and its content (or why it is unreadable).
struct Entry {
    name: String,
    offset_pos: u64,
    next: i16,
    /// The content, the end of its value bytes and the end of its description.
    content: Result<(Content, u64, u64), String>,
}

/// Reads the entry at `pos`; `Err` when even its name and offset cannot be read (or the name is
/// not a C3D name: printable ASCII).
fn read_entry(
    section: &[u8],
    start: u64,
    limit: u64,
    pos: u64,
    processor: Processor,
) -> Result<Entry, String> {
    let at = |p: u64, n: u64| -> Option<&[u8]> {
        (p + n <= limit).then(|| &section[(p - start) as usize..(p + n - start) as usize])
    };
    let head = at(pos, 2).ok_or("entry header runs past the section")?;
    let (nchars, id) = (head[0] as i8, head[1] as i8);
    let name_len = nchars.unsigned_abs() as u64;
    let offset_pos = pos + 2 + name_len;
    let name_bytes = at(pos + 2, name_len).ok_or("name runs past the end of the section")?;
    if !name_bytes
        .iter()
        .all(|b| b.is_ascii_graphic() || *b == b' ')
        || name_bytes.iter().all(|b| *b == b' ')
    {
        return Err(format!(
            "its name is not a C3D name (bytes {:?})",
            &name_bytes[..name_bytes.len().min(12)]
        ));
    }
    let name = String::from_utf8_lossy(name_bytes)
        .trim()
        .to_ascii_uppercase();
    let ob = at(offset_pos, 2).ok_or("offset to the next entry runs past the section")?;
    let next = processor.i16([ob[0], ob[1]]);
    let mut p = offset_pos + 2;
    let content = (|| -> Result<(Content, u64, u64), String> {
        let mut data_end = offset_pos + 2;
        let mut take = |n: u64, what: &str| -> Result<&[u8], String> {
            let s = at(p, n).ok_or_else(|| {
                format!("{what} ({n} bytes at offset {p}) runs past the section's end at {limit}")
            })?;
            p += n;
            Ok(s)
        };
        let content = if id < 0 {
            let dlen = take(1, "description length")?[0] as u64;
            let description = String::from_utf8_lossy(take(dlen, "description")?)
                .trim()
                .to_string();
            Content::Group(Group {
                id: id.unsigned_abs(),
                name: name.clone(),
                description,
            })
        } else {
            let kind = take(1, "data type")?[0] as i8;
            let ndims = take(1, "number of dimensions")?[0] as usize;
            if ndims > 7 {
                return Err(format!("{ndims} dimensions (at most 7)"));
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
                _ => return Err(format!("unknown data type {kind}")),
            };
            let nbytes = (count as u64).saturating_mul(size);
            let data = take(nbytes, "data")?; // bounded by the section before any allocation
            data_end = offset_pos + 2 + 2 + ndims as u64 + nbytes;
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
            // A description that does not fit is no reason to lose the value.
            let description = match take(1, "description length") {
                Ok(d) => {
                    let dlen = d[0] as u64;
                    take(dlen, "description")
                        .map(|s| String::from_utf8_lossy(s).trim().to_string())
                        .unwrap_or_default()
                }
                Err(_) => String::new(),
            };
            Content::Parameter(
                id,
                Parameter {
                    group: String::new(),
                    name: name.clone(),
                    dimensions: dims,
                    value,
                    offset: pos,
                    description,
                },
            )
        };
        Ok((content, data_end, p))
    })();
    Ok(Entry {
        name,
        offset_pos,
        next,
        content,
    })
}

/// Reads the parameter section starting at byte `start`; the header declares it to end at
/// `declared_end`, and entries are read on up to `limit` (the data section, when it starts after
/// the parameters; see `docs/formats.md`, "C3D: tolerant and strict rules"):
/// - entries past `declared_end` but before `limit` are read, with a warning (BTK does the same);
/// - an offset to the next entry that points outside `[start, limit)` (negative, past the data) is
///   replaced by the end of the entry's own bytes, with a warning (byte-swapped offsets of some
///   MIPS writers);
/// - an entry whose content cannot be decoded is skipped (warning) when its next offset is valid;
/// - an entry that cannot be read at all (name not printable ASCII, runs past the section) ends
///   the section, with a warning.
///
/// Every length is checked against the section before it is read or allocated.
pub(crate) fn read_parameters(
    bytes: Bytes<'_>,
    start: u64,
    declared_end: u64,
    limit: u64,
    processor: Processor,
    warnings: &mut Vec<C3dWarning>,
) -> Result<Parameters, C3dError> {
    let section = bytes.slice(start, limit - start, "parameter section")?;
    let mut groups = Vec::new();
    let mut raw_params: Vec<(i8, Parameter)> = Vec::new();
    let mut pos = start + 4;
    let mut overrun_warned = false;
    loop {
        if pos + 2 > limit {
            break; // the section ends without a terminating entry: accept what was read
        }
        let (nchars, id) = (
            section[(pos - start) as usize],
            section[(pos - start + 1) as usize],
        );
        if nchars == 0 || id == 0 {
            break;
        }
        let entry = match read_entry(section, start, limit, pos, processor) {
            Ok(e) => e,
            Err(reason) => {
                warnings.push(C3dWarning::ParameterSectionCut {
                    offset: pos,
                    reason,
                });
                break;
            }
        };
        let stored_next = (entry.next > 0).then(|| entry.offset_pos + entry.next as u64);
        let next_ok = stored_next.filter(|&n| n <= limit);
        let natural_end = entry.content.as_ref().ok().map(|(_, _, end)| *end);
        let entry_end = next_ok.or(natural_end).unwrap_or(pos);
        if !overrun_warned && entry_end > declared_end {
            overrun_warned = true;
            warnings.push(C3dWarning::ParameterSectionOverrun {
                entry: entry.name.clone(),
                offset: pos,
                declared_blocks: (declared_end - start) / super::BLOCK,
                declared_end,
                limit,
            });
        }
        let mut keep = |content: Content| match content {
            Content::Group(g) => groups.push(g),
            Content::Parameter(id, p) => raw_params.push((id, p)),
        };
        match (entry.content, entry.next) {
            // The last entry (offset 0): keep it if it reads, stop.
            (content, 0) => {
                match content {
                    Ok((c, _, _)) => keep(c),
                    Err(reason) => warnings.push(C3dWarning::ParameterSectionCut {
                        offset: pos,
                        reason,
                    }),
                }
                break;
            }
            (Ok((c, data_end, end)), _) => match next_ok {
                // The value fits before the next entry (a description that overruns it is cut).
                Some(n) if n >= data_end => {
                    keep(c);
                    pos = n; // > pos: offset_pos > pos and next ≥ 1
                }
                Some(n) => {
                    warnings.push(C3dWarning::ParameterEntrySkipped {
                        entry: entry.name,
                        offset: pos,
                        reason: format!(
                            "its value runs to byte {data_end}, past the next entry at {n}"
                        ),
                    });
                    pos = n;
                }
                None => {
                    keep(c);
                    warnings.push(C3dWarning::ParameterOffsetRepaired {
                        entry: entry.name,
                        offset: pos,
                        stored: entry.next,
                        used: end,
                    });
                    pos = end; // > pos: the entry holds at least its name and offset
                }
            },
            (Err(reason), _) => match next_ok {
                Some(n) => {
                    warnings.push(C3dWarning::ParameterEntrySkipped {
                        entry: entry.name,
                        offset: pos,
                        reason,
                    });
                    pos = n; // > pos: offset_pos > pos and next ≥ 1
                }
                None => {
                    warnings.push(C3dWarning::ParameterSectionCut {
                        offset: pos,
                        reason: format!("entry {}: {reason}", entry.name),
                    });
                    break;
                }
            },
        }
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
