//! The time-series CSV writer (`timeseries.csv`): a header, then one row per sample; shortest
//! round-trip numbers (ryu), an empty cell where a value is undefined.

use std::io::{self, Write};

use super::columns::{visit, Cell, CellVisitor};
use super::{SampleView, Sink};
use crate::analysis::pipeline::{ContactResult, SampleResult};

/// Writes the time series to `W` (see [`columns::visit`](super::columns::visit) for the
/// columns).
#[derive(Debug)]
pub struct CsvSink<W: Write> {
    out: W,
    contact_names: Vec<String>,
}

impl<W: Write> CsvSink<W> {
    /// A writer for contacts `contact_names`; writes the header line.
    pub fn new(mut out: W, contact_names: &[String]) -> io::Result<Self> {
        writeln!(out, "{}", super::columns::names(contact_names).join(","))?;
        Ok(Self {
            out,
            contact_names: contact_names.to_vec(),
        })
    }

    /// The writer.
    pub fn into_inner(self) -> W {
        self.out
    }
}

impl<W: Write> Sink for CsvSink<W> {
    fn sample(&mut self, s: &SampleView<'_>) -> io::Result<()> {
        write_row(&mut self.out, s.result, s.contacts, &self.contact_names)
    }
}

struct Row<'a, W: Write> {
    out: &'a mut W,
    names: &'a [String],
    first: bool,
    error: io::Result<()>,
}

impl<W: Write> Row<'_, W> {
    #[inline]
    fn write(&mut self, cell: Cell) -> io::Result<()> {
        if !self.first {
            self.out.write_all(b",")?;
        }
        self.first = false;
        match cell {
            Cell::Number(v) if v.is_finite() => {
                // Shortest round-trip digits (ryu): several times faster than `Display`.
                let mut buf = ryu::Buffer::new();
                self.out.write_all(buf.format_finite(v).as_bytes())
            }
            Cell::Number(_) | Cell::Empty => Ok(()), // never a NaN: an empty cell
            Cell::Flag(b) => self.out.write_all(if b { b"1" } else { b"0" }),
            Cell::Code(c) => self.out.write_all(c.as_bytes()),
            Cell::Contacts(mask) => {
                let mut any = false;
                for (i, name) in self.names.iter().enumerate() {
                    if mask & (1 << i) != 0 {
                        if any {
                            self.out.write_all(b"+")?;
                        }
                        self.out.write_all(name.as_bytes())?;
                        any = true;
                    }
                }
                if any {
                    Ok(())
                } else {
                    self.out.write_all(b"-")
                }
            }
        }
    }
}

impl<W: Write> CellVisitor for Row<'_, W> {
    #[inline]
    fn sample_cell(&mut self, _: &'static str, cell: Cell) {
        if self.error.is_ok() {
            self.error = self.write(cell);
        }
    }
    #[inline]
    fn contact_cell(&mut self, _: usize, _: &'static str, cell: Cell) {
        if self.error.is_ok() {
            self.error = self.write(cell);
        }
    }
}

/// Writes one row of the time-series CSV, newline included (no allocation).
pub fn write_row(
    w: &mut impl Write,
    s: &SampleResult,
    contacts: &[ContactResult],
    contact_names: &[String],
) -> io::Result<()> {
    let mut row = Row {
        out: w,
        names: contact_names,
        first: true,
        error: Ok(()),
    };
    visit(s, contacts, &mut row);
    row.error?;
    row.out.write_all(b"\n")
}
