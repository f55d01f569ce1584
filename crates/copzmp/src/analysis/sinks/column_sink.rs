//! The time series in memory, one vector per column (for numpy): numbers as `f64` (an empty
//! cell is NaN, its status column says why; a flag is 0 or 1), codes interned.

use super::columns::{loaded_names, visit, Cell, CellVisitor};
use super::{SampleView, Sink};

/// The values of one column.
#[derive(Debug, Clone, PartialEq)]
pub enum ColumnData {
    /// Numbers (NaN where the cell is empty).
    Numbers(Vec<f64>),
    /// Codes: an index per sample into the table of distinct codes, in order of appearance.
    Codes(Vec<u32>, Vec<String>),
}

/// Collects every column of every sample (see [`columns::visit`](super::columns::visit)).
///
/// ```
/// use copzmp::analysis::sinks::ColumnSink;
/// let sink = ColumnSink::new(&["left".to_string()], 10);
/// assert_eq!(sink.names()[4], "left.normal_force");
/// ```
#[derive(Debug, Clone)]
pub struct ColumnSink {
    contact_names: Vec<String>,
    names: Vec<String>,
    columns: Vec<ColumnData>,
    /// `(column, mask, code index)` of the loaded-contact masks seen (no string per sample).
    masks: Vec<(usize, u64, u32)>,
}

impl ColumnSink {
    /// A sink for contacts `contact_names`, room for `samples` samples.
    pub fn new(contact_names: &[String], samples: usize) -> Self {
        struct Kinds(Vec<bool>);
        impl CellVisitor for Kinds {
            fn sample_cell(&mut self, _: &'static str, cell: Cell) {
                self.0
                    .push(matches!(cell, Cell::Code(_) | Cell::Contacts(_)));
            }
            fn contact_cell(&mut self, _: usize, _: &'static str, cell: Cell) {
                self.0
                    .push(matches!(cell, Cell::Code(_) | Cell::Contacts(_)));
            }
        }
        let mut kinds = Kinds(Vec::new());
        let contacts = vec![crate::analysis::pipeline::ContactResult::EMPTY; contact_names.len()];
        visit(
            &crate::analysis::pipeline::SampleResult::empty(),
            &contacts,
            &mut kinds,
        );
        let columns = kinds
            .0
            .iter()
            .map(|&code| {
                if code {
                    ColumnData::Codes(Vec::with_capacity(samples), Vec::new())
                } else {
                    ColumnData::Numbers(Vec::with_capacity(samples))
                }
            })
            .collect();
        Self {
            contact_names: contact_names.to_vec(),
            names: super::columns::names(contact_names),
            columns,
            masks: Vec::new(),
        }
    }

    /// The column names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The columns, in the order of [`ColumnSink::names`].
    pub fn columns(&self) -> &[ColumnData] {
        &self.columns
    }

    /// `(name, values)` of every column.
    pub fn into_columns(self) -> Vec<(String, ColumnData)> {
        self.names.into_iter().zip(self.columns).collect()
    }
}

struct Fill<'a> {
    sink: &'a mut ColumnSink,
    next: usize,
}

impl Fill<'_> {
    fn push(&mut self, cell: Cell) {
        let k = self.next;
        self.next += 1;
        let (Some(column), masks, names) = (
            self.sink.columns.get_mut(k),
            &mut self.sink.masks,
            &self.sink.contact_names,
        ) else {
            return;
        };
        match (column, cell) {
            (ColumnData::Numbers(v), Cell::Number(x)) => {
                v.push(if x.is_finite() { x } else { f64::NAN })
            }
            (ColumnData::Numbers(v), Cell::Flag(b)) => v.push(f64::from(u8::from(b))),
            (ColumnData::Numbers(v), _) => v.push(f64::NAN),
            (ColumnData::Codes(v, table), Cell::Code(c)) => v.push(intern(table, c)),
            (ColumnData::Codes(v, table), Cell::Contacts(mask)) => {
                let index = match masks.iter().find(|(c, m, _)| *c == k && *m == mask) {
                    Some((_, _, i)) => *i,
                    None => {
                        let mut text = String::new();
                        loaded_names(mask, names, &mut text);
                        let i = intern(table, &text);
                        masks.push((k, mask, i));
                        i
                    }
                };
                v.push(index);
            }
            (ColumnData::Codes(v, table), _) => v.push(intern(table, "")),
        }
    }
}

fn intern(table: &mut Vec<String>, code: &str) -> u32 {
    match table.iter().position(|t| t == code) {
        Some(k) => k as u32,
        None => {
            table.push(code.to_owned());
            (table.len() - 1) as u32
        }
    }
}

impl CellVisitor for Fill<'_> {
    fn sample_cell(&mut self, _: &'static str, cell: Cell) {
        self.push(cell);
    }
    fn contact_cell(&mut self, _: usize, _: &'static str, cell: Cell) {
        self.push(cell);
    }
}

impl Sink for ColumnSink {
    fn sample(&mut self, s: &SampleView<'_>) -> std::io::Result<()> {
        let mut fill = Fill {
            sink: self,
            next: 0,
        };
        visit(s.result, s.contacts, &mut fill);
        Ok(())
    }
}
