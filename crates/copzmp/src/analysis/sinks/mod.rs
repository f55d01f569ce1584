//! Where the samples of [`Pipeline::run_into`](super::Pipeline::run_into) go: one [`Sink`] trait,
//! implemented by the time-series CSV writer ([`CsvSink`]), the summary
//! ([`SummaryBuilder`](super::summary::SummaryBuilder)), the plot series
//! ([`PlotData`](super::plots::PlotData)) and the in-memory columns of the Python package
//! ([`ColumnSink`]). Several sinks run in one pass as a tuple `(a, b, c)` or through `&mut`.
//!
//! The columns of the time series are listed once, in [`columns::visit`]: the CSV header, the
//! CSV row and the column sink all come from it, so adding a column is one line there (and its
//! line in `docs/formats.md`, "Analysis output").

mod column_sink;
pub mod columns;
pub mod csv;

pub use column_sink::{ColumnData, ColumnSink};
pub use columns::{Cell, CellVisitor};
pub use csv::CsvSink;

use super::pipeline::{ContactResult, Pipeline, SampleResult};
use super::sources::Workspace;

/// One computed sample, as a sink sees it.
#[derive(Debug, Clone, Copy)]
pub struct SampleView<'a> {
    /// The sample's result.
    pub result: &'a SampleResult,
    /// Its per-contact results, in trial order.
    pub contacts: &'a [ContactResult],
    /// The recording's workspace for this sample (sole poses, gravito-inertial wrench).
    pub workspace: &'a Workspace,
    /// The pipeline (for support polygons and ZMP support areas on demand).
    pub pipeline: &'a Pipeline,
    /// Number of samples of the recording.
    pub samples: usize,
}

/// Receives every sample of a run, in order. `sample` must not allocate per sample where the
/// sink's output does not grow (the CSV writer and the summary do not).
pub trait Sink {
    /// Takes one sample.
    fn sample(&mut self, s: &SampleView<'_>) -> std::io::Result<()>;
}

impl<S: Sink + ?Sized> Sink for &mut S {
    fn sample(&mut self, s: &SampleView<'_>) -> std::io::Result<()> {
        (**self).sample(s)
    }
}

impl<S: Sink> Sink for Option<S> {
    fn sample(&mut self, s: &SampleView<'_>) -> std::io::Result<()> {
        match self {
            Some(sink) => sink.sample(s),
            None => Ok(()),
        }
    }
}

macro_rules! tuple_sink {
    ($($name:ident),+) => {
        impl<$($name: Sink),+> Sink for ($($name,)+) {
            #[allow(non_snake_case)]
            fn sample(&mut self, s: &SampleView<'_>) -> std::io::Result<()> {
                let ($($name,)+) = self;
                $($name.sample(s)?;)+
                Ok(())
            }
        }
    };
}
tuple_sink!(A, B);
tuple_sink!(A, B, C);
tuple_sink!(A, B, C, D);

impl Sink for super::summary::SummaryBuilder {
    fn sample(&mut self, s: &SampleView<'_>) -> std::io::Result<()> {
        self.add(s.result, s.contacts);
        Ok(())
    }
}

impl Sink for super::plots::PlotData {
    /// The sample's points, the footprints and support polygon when the loaded contacts change, and the ZMP
    /// support area at a few instants (when the pipeline computes it).
    fn sample(&mut self, v: &SampleView<'_>) -> std::io::Result<()> {
        let (s, ws, pipeline) = (v.result, v.workspace, v.pipeline);
        self.add(s, v.contacts);
        self.add_footprints(s, &ws.soles);
        self.add_support(s, || {
            pipeline.support_polygon(s.loaded, &ws.soles, &s.plane)
        });
        if let Some(friction) = pipeline.zmp_area_friction() {
            self.add_zmp_area(s, v.samples, || {
                pipeline
                    .zmp_area(s, &ws.soles, friction, &ws.gravito_inertial)
                    .ok()
                    .map(|m| m.area.polygon)
            });
        }
        Ok(())
    }
}
