//! Events marked in the lab: the `EVENT` parameter group and the header's event section (C3D
//! User Guide, "The EVENT group" and "The header section", words 150–234).
//!
//! - `EVENT` group: `USED` events, `LABELS` (e.g. `Foot Strike`, `Foot Off`), `CONTEXTS`
//!   (`Left`, `Right`, `General`), `DESCRIPTIONS`, and `TIMES` of dimensions `[2, USED]`:
//!   minutes then seconds, the time being `60 · minutes + seconds`.
//! - Header: word 150 holds the key 12345 when the section is used, word 151 the number of
//!   events (at most 18), words 153–188 their times as floats (s), words 189–197 one display
//!   flag byte each, words 199–234 four-character labels (e.g. `RHS `, `RTO `).
//!
//! **Clock.** The C3D User Guide counts `EVENT:TIMES` "from the start of the trial where the
//! first 3D sample (frame 1) is time 0.0", the clock of this crate's series (frame `f` at
//! `(f − 1) / rate`, [`C3d::start_time`]); header event times count from the first frame *stored*
//! (header word 4), whatever its number, so [`C3dEvent::time`] adds [`C3d::start_time`] to them.
//! [`C3dEvent::stored_time`] keeps the value as written.
//!
//! Kept apart from the rest of the reader: the events are read from the parameters already
//! parsed and, for the header section, from the file's first block.

use super::bytes::Processor;
use super::{C3d, C3dError, BLOCK};
use crate::algorithms::gait_events::GaitEventKind;

/// Where an event was read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventSource {
    /// The `EVENT` parameter group.
    Group,
    /// The header's event section.
    Header,
}

/// One event marked in the lab.
#[derive(Debug, Clone, PartialEq)]
pub struct C3dEvent {
    /// Label as stored (`Foot Strike`, `RHS`, …), trimmed.
    pub label: String,
    /// Context (`Left`, `Right`, `General`); empty when not given (header events).
    pub context: String,
    /// Description; empty when not given.
    pub description: String,
    /// Time as stored, s (the clock of the `EVENT` group or of the header event section:
    /// docs/formats.md, "Gait events").
    pub stored_time: f64,
    /// Time on the crate's clock (the series' `time` column), s.
    pub time: f64,
    /// Where it was read.
    pub source: EventSource,
}

impl C3dEvent {
    /// The gait event this label names, if any: foot strike for `Foot Strike`, `Heel Strike`,
    /// `Initial Contact`, `…HS`, `…IC`, `…FS`; foot off for `Foot Off`, `Toe Off`, `…TO`,
    /// `…FO` (case-insensitive; the one-letter side prefix `L`/`R` of header labels allowed).
    ///
    /// ```
    /// use copzmp::io::c3d::{C3dEvent, EventSource};
    /// use copzmp::algorithms::gait_events::GaitEventKind;
    /// let e = |label: &str| C3dEvent { label: label.into(), context: String::new(),
    ///     description: String::new(), stored_time: 1.0, time: 1.0, source: EventSource::Header };
    /// assert_eq!(e("Foot Strike").kind(), Some(GaitEventKind::FootStrike));
    /// assert_eq!(e("RTO").kind(), Some(GaitEventKind::FootOff));
    /// assert_eq!(e("General").kind(), None);
    /// ```
    pub fn kind(&self) -> Option<GaitEventKind> {
        let l = self.label.trim().to_ascii_lowercase();
        let words = |w: &[&str]| w.iter().any(|w| l.contains(w));
        if words(&["strike", "initial contact", "contact"]) {
            return Some(GaitEventKind::FootStrike);
        }
        if words(&["foot off", "toe off", "foot-off", "toe-off"]) {
            return Some(GaitEventKind::FootOff);
        }
        let code = l
            .strip_prefix(['l', 'r'])
            .filter(|c| c.len() == 2)
            .unwrap_or(&l);
        match code {
            "hs" | "ic" | "fs" => Some(GaitEventKind::FootStrike),
            "to" | "fo" => Some(GaitEventKind::FootOff),
            _ => None,
        }
    }

    /// The side from the context or the label's first letter: `"left"`, `"right"` or `""`.
    ///
    /// ```
    /// use copzmp::io::c3d::{C3dEvent, EventSource};
    /// let e = C3dEvent { label: "LHS".into(), context: String::new(), description: String::new(),
    ///     stored_time: 1.0, time: 1.0, source: EventSource::Header };
    /// assert_eq!(e.side(), "left");
    /// ```
    pub fn side(&self) -> &'static str {
        let c = self.context.trim().to_ascii_lowercase();
        if c.starts_with("left") {
            return "left";
        }
        if c.starts_with("right") {
            return "right";
        }
        let l = self.label.trim();
        if l.len() <= 4 {
            match l.as_bytes().first().map(u8::to_ascii_lowercase) {
                Some(b'l') => return "left",
                Some(b'r') => return "right",
                _ => {}
            }
        }
        ""
    }
}

const EVENT: &str = "EVENT";
/// Key of a used header event section (word 150).
const HEADER_EVENT_KEY: u16 = 12345;
/// Most events the header holds.
const HEADER_EVENTS: usize = 18;

impl C3d {
    /// Events of the `EVENT` group (none when the group or `USED` is absent or zero).
    ///
    /// ```no_run
    /// let f = copzmp::io::c3d::C3d::read("walk.c3d").unwrap();
    /// for e in f.event_group().unwrap() { println!("{} {} {}", e.context, e.label, e.time); }
    /// ```
    pub fn event_group(&self) -> Result<Vec<C3dEvent>, C3dError> {
        let p = &self.parameters;
        let used = match p.integer(EVENT, "USED")? {
            None => return Ok(Vec::new()),
            Some(u) if u <= 0 => return Ok(Vec::new()),
            Some(u) => u as usize,
        };
        let times = p
            .numbers_extended(EVENT, "TIMES")?
            .ok_or_else(|| C3dError::missing(EVENT, "TIMES"))?;
        if times.len() < 2 * used {
            return Err(C3dError::bad_param(
                EVENT,
                "TIMES",
                format!(
                    "{} values for USED = {used} events (2 each: minutes, seconds)",
                    times.len()
                ),
            ));
        }
        let labels = p.strings_extended(EVENT, "LABELS").unwrap_or_default();
        let contexts = p.strings_extended(EVENT, "CONTEXTS").unwrap_or_default();
        let descriptions = p
            .strings_extended(EVENT, "DESCRIPTIONS")
            .unwrap_or_default();
        let mut out = Vec::with_capacity(used);
        for i in 0..used {
            let stored_time = 60.0 * times[2 * i] + times[2 * i + 1];
            if !stored_time.is_finite() {
                return Err(C3dError::bad_param(
                    EVENT,
                    "TIMES",
                    format!("event {}: time is not finite", i + 1),
                ));
            }
            let get = |v: &[String]| v.get(i).cloned().unwrap_or_default();
            out.push(C3dEvent {
                label: get(&labels),
                context: get(&contexts),
                description: get(&descriptions),
                stored_time,
                time: stored_time,
                source: EventSource::Group,
            });
        }
        Ok(out)
    }

    /// Events of the header's event section; `header_block` is the file's first 512 bytes (or
    /// the whole file). None when the section's key (word 150) is not 12345.
    ///
    /// ```no_run
    /// let bytes = std::fs::read("walk.c3d").unwrap();
    /// let f = copzmp::io::c3d::C3d::from_bytes(&bytes).unwrap();
    /// println!("{:?}", f.header_events(&bytes).unwrap());
    /// ```
    pub fn header_events(&self, header_block: &[u8]) -> Result<Vec<C3dEvent>, C3dError> {
        if (header_block.len() as u64) < BLOCK {
            return Err(C3dError::Truncated {
                what: "header block (events)",
                offset: 0,
                end: BLOCK,
                file_len: header_block.len() as u64,
            });
        }
        let proc_: Processor = self.processor;
        let word = |n: usize| proc_.u16([header_block[2 * (n - 1)], header_block[2 * n - 1]]);
        if word(150) != HEADER_EVENT_KEY {
            return Ok(Vec::new());
        }
        let count = word(151) as usize;
        if count > HEADER_EVENTS {
            return Err(C3dError::AbsurdCount {
                what: "header events (word 151)",
                count: count as u64,
                reason: format!("the header holds at most {HEADER_EVENTS}"),
            });
        }
        let start = self.start_time();
        let mut out = Vec::with_capacity(count);
        for i in 0..count {
            let at = 2 * 152 + 4 * i; // word 153 onward
            let b = &header_block[at..at + 4];
            let stored_time = proc_.f32([b[0], b[1], b[2], b[3]]);
            if !stored_time.is_finite() {
                return Err(C3dError::AbsurdCount {
                    what: "header event time",
                    count: i as u64 + 1,
                    reason: "the time is not finite".to_string(),
                });
            }
            let at = 2 * 198 + 4 * i; // word 199 onward
            let label = String::from_utf8_lossy(&header_block[at..at + 4])
                .trim_matches([' ', '\0'])
                .to_string();
            out.push(C3dEvent {
                label,
                context: String::new(),
                description: String::new(),
                stored_time,
                time: stored_time + start,
                source: EventSource::Header,
            });
        }
        Ok(out)
    }

    /// The lab's events: those of the `EVENT` group when it holds any, else the header's (writers
    /// that fill both repeat the same events). In time order.
    ///
    /// ```no_run
    /// let bytes = std::fs::read("walk.c3d").unwrap();
    /// let f = copzmp::io::c3d::C3d::from_bytes(&bytes).unwrap();
    /// for e in f.lab_events(&bytes).unwrap() { println!("{:?} {}", e.kind(), e.time); }
    /// ```
    pub fn lab_events(&self, header_block: &[u8]) -> Result<Vec<C3dEvent>, C3dError> {
        let mut events = self.event_group()?;
        if events.is_empty() {
            events = self.header_events(header_block)?;
        }
        events.sort_by(|a, b| a.time.total_cmp(&b.time));
        Ok(events)
    }
}

/// Lab events are shown beside a detected event of the same kind within this window, s.
pub const LAB_MATCH_WINDOW: f64 = 0.1;

/// Gait events detected on one plate.
#[derive(Debug, Clone, PartialEq)]
pub struct PlateEvents {
    /// 1-based plate number.
    pub plate: usize,
    /// What the detector found.
    pub detection: crate::algorithms::gait_events::EventDetection,
}

impl super::ForcePlateSeries {
    /// The force normal to plate `p`'s own surface (0-based), N, per sample: `F · n` with `F` the
    /// force on the subject and `n` the surface normal toward the subject (positive when loaded,
    /// whatever the plate's orientation).
    ///
    /// ```
    /// fn loaded_share(s: &copzmp::io::c3d::ForcePlateSeries) -> f64 {
    ///     let f = s.normal_force(0);
    ///     f.iter().filter(|&&v| v > 20.0).count() as f64 / f.len() as f64
    /// }
    /// ```
    pub fn normal_force(&self, p: usize) -> Vec<f64> {
        (0..self.len())
            .map(|k| {
                self.sample(k, p)
                    .map_or(f64::NAN, |s| s.wrench.force.dot(&s.surface.normal))
            })
            .collect()
    }

    /// Foot strikes and foot offs of every plate, from its normal force
    /// ([`crate::algorithms::gait_events::detect_gait_events`]).
    ///
    /// ```
    /// use copzmp::algorithms::gait_events::EventOptions;
    /// fn strikes(s: &copzmp::io::c3d::ForcePlateSeries) -> usize {
    ///     s.gait_events(&EventOptions::default()).unwrap().iter()
    ///         .map(|p| p.detection.events.len()).sum()
    /// }
    /// ```
    pub fn gait_events(
        &self,
        options: &crate::algorithms::gait_events::EventOptions,
    ) -> Result<Vec<PlateEvents>, crate::algorithms::gait_events::EventError> {
        let times: Vec<f64> = (0..self.len()).map(|k| self.time(k)).collect();
        (0..self.plates.len())
            .filter(|&p| self.plates[p].plate.is_ok())
            .map(|p| {
                let f = self.normal_force(p);
                Ok(PlateEvents {
                    plate: p + 1,
                    detection: crate::algorithms::gait_events::detect_gait_events(
                        &times, &f, options,
                    )?,
                })
            })
            .collect()
    }
}

/// Writes detected events as CSV, in time order: `time` (s), `plate` (1-based), `event`
/// (`foot_strike`, `foot_off`), `normal_force` (N, measured at the event's first sample), then
/// the nearest lab event of the same kind within [`LAB_MATCH_WINDOW`]: `lab_label`, `lab_time`
/// (s, the crate's clock) and `dt` (detected − lab, s), empty when there is none.
///
/// ```
/// let mut out = Vec::new();
/// copzmp::io::c3d::write_events_csv(&[], &[], &mut out).unwrap();
/// assert_eq!(String::from_utf8(out).unwrap(), "time,plate,event,normal_force,lab_label,lab_time,dt\n");
/// ```
pub fn write_events_csv(
    plates: &[PlateEvents],
    lab: &[C3dEvent],
    mut w: impl std::io::Write,
) -> std::io::Result<()> {
    writeln!(w, "time,plate,event,normal_force,lab_label,lab_time,dt")?;
    let mut rows: Vec<(usize, &crate::algorithms::gait_events::GaitEvent)> = plates
        .iter()
        .flat_map(|p| p.detection.events.iter().map(move |e| (p.plate, e)))
        .collect();
    rows.sort_by(|a, b| a.1.time.total_cmp(&b.1.time).then(a.0.cmp(&b.0)));
    let mut ryu = ryu::Buffer::new();
    for (plate, e) in rows {
        write!(w, "{},{plate},{},", ryu.format(e.time), e.kind.code())?;
        writeln!(w, "{},{}", ryu.format(e.normal_force), lab_cells(e, lab))?;
    }
    Ok(())
}

/// `lab_label,lab_time,dt` of the lab event nearest `e` (same kind, within the window).
fn lab_cells(e: &crate::algorithms::gait_events::GaitEvent, lab: &[C3dEvent]) -> String {
    let best = lab
        .iter()
        .filter(|l| l.kind() == Some(e.kind))
        .map(|l| (l, e.time - l.time))
        .filter(|(_, dt)| dt.abs() <= LAB_MATCH_WINDOW)
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    match best {
        Some((l, dt)) => {
            let label = if l.context.is_empty() {
                l.label.clone()
            } else {
                format!("{} {}", l.context, l.label)
            };
            let label = label.replace([',', '"', '\n'], " ");
            format!(
                "{label},{},{}",
                ryu::Buffer::new().format(l.time),
                ryu::Buffer::new().format(dt)
            )
        }
        None => ",,".to_string(),
    }
}
