//! Analysis of a scene: the per-attractor bounds and checks, the Table 1 procedure, the critical
//! points of the full field and the numeric onset, plus the grid, isolines and streamlines drawn
//! from it.

pub mod bifurcation;
pub mod critical_points;
pub mod cross_section;
pub mod grid;
pub mod heat_scale;
pub mod isolines;
pub mod onset;
pub mod onset_search;
pub mod report;
pub mod streamlines;
pub mod table1;

pub use critical_points::{
    Crease, CriticalKind, CriticalPoint, CriticalPoints, SearchOptions, find_critical_points,
};
pub use grid::Grid;
pub use heat_scale::{HeatScale, HeatScaling};
pub use isolines::{Isoline, LevelSpacing, Polyline, isoline_levels, isolines};
pub use onset::{OnsetOptions, numeric_onset};
pub use report::{
    AnalysisOptions, AnalysisReport, AttractorReport, ObstacleReport, analyze, attractor_reports,
};
pub use streamlines::{
    Streamline, StreamlineOptions, StreamlineStop, streamline, streamline_seeds, streamlines,
};
pub use table1::{StepStatus, StepValue, Table1Step, ValueKind, table1};
