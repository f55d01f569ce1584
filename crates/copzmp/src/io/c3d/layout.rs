//! How many frames, and how many analog samples per frame, the data section holds, when the file
//! contradicts itself (`docs/formats.md`, "C3D: tolerant and strict rules", rule "frames and analog
//! samples").
//!
//! The candidates, in order of preference:
//! - points per frame: the header (word 2), `POINT:USED`;
//! - frames: the header (`last − first + 1`), `POINT:FRAMES` (16-bit, read unsigned), and
//!   `TRIAL:ACTUAL_START_FIELD`/`ACTUAL_END_FIELD` (two 16-bit words each, for > 65535 frames);
//! - analog samples per frame: header word 3 / `ANALOG:USED`, `ANALOG:RATE / POINT:RATE` when
//!   it is a whole number, header word 10.
//!
//! Every combination gives a data-section size `frames × (4 · points + channels · samples) ×
//! word`. The first combination that *fits tightly* — at most the bytes after the data start, and less than one
//! 512-byte block short of them (C3D pads the section to whole blocks) — is read; if none does,
//! the first that fits at all (a file with blocks appended after its data); if none fits,
//! the file is refused with an error naming the values that were tried. Any candidate that
//! disagrees with the one read is a warning. Numbers are never read with a layout the file's
//! size contradicts.

use super::{C3dError, C3dWarning, Header, Parameters, BLOCK};

pub(crate) struct Inputs<'a> {
    pub header: &'a Header,
    pub parameters: &'a Parameters,
    pub channel_count: usize,
    pub frame_rate: f64,
    pub analog_rate: Option<f64>,
    pub word_size: u64,
    pub available: u64,
    pub dstart: u64,
    pub file_len: u64,
}

pub(crate) struct Layout {
    pub points: usize,
    pub frames: usize,
    pub samples_per_frame: usize,
    pub analog_rate: f64,
    pub warnings: Vec<C3dWarning>,
}

/// Frames of `TRIAL:ACTUAL_START_FIELD..=ACTUAL_END_FIELD` (each two 16-bit words, low first).
fn trial_frames(p: &Parameters) -> Option<usize> {
    let field = |name: &str| -> Option<u64> {
        let v = p.get("TRIAL", name)?.integers()?;
        let lo = *v.first()? as u16 as u64;
        let hi = v.get(1).map(|&h| h as u16 as u64).unwrap_or(0);
        Some(lo + (hi << 16))
    };
    let (s, e) = (field("ACTUAL_START_FIELD")?, field("ACTUAL_END_FIELD")?);
    (e >= s && s > 0).then(|| (e - s + 1) as usize)
}

fn dedupe(v: &mut Vec<(&'static str, usize)>) {
    let mut seen = Vec::with_capacity(v.len());
    v.retain(|&(_, n)| {
        let new = !seen.contains(&n);
        seen.push(n);
        new
    });
}

pub(crate) fn resolve(i: &Inputs<'_>) -> Result<Layout, C3dError> {
    let h = i.header;
    let mut frames: Vec<(&'static str, usize)> = Vec::with_capacity(3);
    let header_frames =
        (h.last_frame >= h.first_frame).then(|| (h.last_frame - h.first_frame) as usize + 1);
    if let Some(n) = header_frames {
        frames.push(("the header", n));
    }
    if let Some(n) = i
        .parameters
        .get("POINT", "FRAMES")
        .and_then(|p| p.integers())
        .and_then(|v| v.first().map(|&n| n as u16 as usize))
        .filter(|&n| n > 0)
    {
        frames.push(("POINT:FRAMES", n));
    }
    if let Some(n) = trial_frames(i.parameters) {
        frames.push(("TRIAL:ACTUAL_START_FIELD/END_FIELD", n));
    }
    if frames.is_empty() {
        return Err(C3dError::AbsurdCount {
            what: "header last frame",
            count: h.last_frame as u64,
            reason: format!(
                "it is before the first frame {} and no parameter gives the frame count",
                h.first_frame
            ),
        });
    }
    let values = h.analog_values_per_frame as usize;
    let ch = i.channel_count;
    let mut spf: Vec<(&'static str, usize)> = Vec::with_capacity(3);
    if ch == 0 {
        spf.push(("the header", 0));
    } else {
        if values % ch == 0 {
            spf.push(("the header", values / ch));
        }
        if let Some(r) = i.analog_rate.filter(|_| i.frame_rate > 0.0) {
            let ratio = r / i.frame_rate;
            let n = ratio.round();
            if (ratio - n).abs() < 1e-6 * ratio.max(1.0) && (1.0..=65535.0).contains(&n) {
                spf.push(("ANALOG:RATE / POINT:RATE", n as usize));
            }
        }
        if h.analog_samples_per_frame > 0 {
            spf.push(("header word 10", h.analog_samples_per_frame as usize));
        }
        if spf.is_empty() {
            return Err(C3dError::AbsurdCount {
                what: "header analog values per frame",
                count: values as u64,
                reason: format!(
                    "not a multiple of ANALOG:USED = {ch}, and neither ANALOG:RATE / POINT:RATE nor header word 10 gives the samples per frame"
                ),
            });
        }
    }
    let mut points: Vec<(&'static str, usize)> = vec![("the header", h.point_count as usize)];
    if let Some(n) = i
        .parameters
        .get("POINT", "USED")
        .and_then(|p| p.integers())
        .and_then(|v| v.first().map(|&n| n as u16 as usize))
    {
        points.push(("POINT:USED", n));
    }
    // Sources that agree are one candidate (named after the first).
    dedupe(&mut points);
    dedupe(&mut frames);
    dedupe(&mut spf);
    let mut np = points[0].1;
    let size_with = |np: usize, f: usize, s: usize| -> u64 {
        let frame = (4 * np as u64 + (ch * s) as u64) * i.word_size;
        frame * f as u64 // ≤ 2^18 · 2^16 · 2^16 · 4: no overflow in u64
    };
    let mut tight = None;
    let mut loose = None;
    for (pi, &(_, n_p)) in points.iter().enumerate() {
        for (fi, &(_, f)) in frames.iter().enumerate() {
            for (si, &(_, s)) in spf.iter().enumerate() {
                let n = size_with(n_p, f, s);
                if n <= i.available {
                    if i.available - n < BLOCK && tight.is_none() {
                        tight = Some((pi, fi, si));
                    }
                    if loose.is_none() {
                        loose = Some((pi, fi, si));
                    }
                }
            }
        }
    }
    if let Some((pi, _, _)) = tight.or(loose) {
        np = points[pi].1;
    }
    let size = |f: usize, s: usize| size_with(np, f, s);
    let Some((pi, fi, si)) = tight.or(loose) else {
        let (f, s) = (frames[0].1, spf[0].1);
        if frames.len() == 1 && spf.len() == 1 && points.len() == 1 {
            return Err(C3dError::Truncated {
                what: "data section (frames × frame size from the header)",
                offset: i.dstart,
                end: i.dstart + size(f, s),
                file_len: i.file_len,
            });
        }
        let tried: Vec<String> = frames
            .iter()
            .flat_map(|&(fs, f)| {
                spf.iter().map(move |&(ss, s)| {
                    format!(
                        "{f} frames ({fs}) × {s} analog samples ({ss}) need {} bytes",
                        size(f, s)
                    )
                })
            })
            .collect();
        return Err(C3dError::Inconsistent {
            what: "frame count and analog samples per frame",
            reason: format!(
                "no reading fits the {} bytes of the data section (from byte {}): {}",
                i.available,
                i.dstart,
                tried.join("; ")
            ),
        });
    };
    let (frame_src, f) = frames[fi];
    let (spf_src, s) = spf[si];
    let why = |n: u64| {
        if tight.is_some() {
            format!(
                "{n} bytes of frames fill the {} bytes of the data section to its last block",
                i.available
            )
        } else {
            format!(
                "no reading fills the data section ({} bytes); this is the first that fits ({n} bytes)",
                i.available
            )
        }
    };
    let mut warnings = Vec::new();
    if pi > 0 || points.len() > 1 {
        let (chosen_src, chosen) = points[pi];
        for &(src, n) in &points {
            if n != chosen {
                warnings.push(C3dWarning::PointCountConflict {
                    header: h.point_count as usize,
                    parameter: "POINT:USED",
                    other: if src == "the header" { chosen } else { n },
                    chosen,
                    taken_from: chosen_src,
                    reason: why(size(f, s)),
                });
            }
        }
    }
    for &(src, n) in &frames {
        if n != f {
            let (header, parameter, other) = if src == "the header" {
                (n, frame_src, f)
            } else {
                (header_frames.unwrap_or(0), src, n)
            };
            warnings.push(C3dWarning::FrameCountConflict {
                header,
                parameter,
                other,
                chosen: f,
                reason: why(size(f, s)),
            });
        }
    }
    let header_spf = if ch > 0 && values % ch == 0 {
        values / ch
    } else {
        0
    };
    for &(src, n) in &spf {
        if n != s && src != "the header" {
            warnings.push(C3dWarning::AnalogSamplesConflict {
                header: header_spf,
                values,
                channels: ch,
                other_source: src,
                other: n,
                chosen: s,
                reason: why(size(f, s)),
            });
        }
    }
    if ch > 0 && header_spf != s && !spf.iter().any(|&(src, n)| src != "the header" && n != s) {
        warnings.push(C3dWarning::AnalogSamplesConflict {
            header: header_spf,
            values,
            channels: ch,
            other_source: spf_src,
            other: s,
            chosen: s,
            reason: why(size(f, s)),
        });
    }
    // The analog rate must be the one of the samples read, or every analog time is wrong.
    let frame_based = i.frame_rate * s as f64;
    let analog_rate = match i.analog_rate {
        Some(r)
            if ch == 0 || (r - frame_based).abs() <= 1e-6 * r.max(1.0) || i.frame_rate == 0.0 =>
        {
            r
        }
        _ if ch == 0 => frame_based,
        _ => {
            warnings.push(C3dWarning::AnalogRateMissing {
                rate: frame_based,
                samples_per_frame: s,
            });
            frame_based
        }
    };
    Ok(Layout {
        points: np,
        frames: f,
        samples_per_frame: s,
        analog_rate,
        warnings,
    })
}
