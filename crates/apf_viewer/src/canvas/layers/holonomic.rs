//! The holonomic point's path, for comparison with the unicycle's, drawn from the style table.

use apf_figure::style::Symbol;

use super::mesh_cache::MeshKey;
use super::shapes::{any_on_screen, polyline, visible_runs};
use super::{LayerView, Painting};
use crate::canvas::style;

/// The legend's symbols of the layer: the path, where on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let ticks = view
        .outputs
        .simulation(apf_core::sim::Model::Point)
        .ticks
        .iter()
        .map(|k| k.position);
    if any_on_screen(view.t, ticks) {
        vec![Symbol::HolonomicPath]
    } else {
        Vec::new()
    }
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let run = p.outputs.simulation(apf_core::sim::Model::Point);
    let key = MeshKey::new(p.t, p.painter.ctx().pixels_per_point())
        .with(p.outputs.revision)
        .with(run.ticks.len() as u64);
    let t = p.t;
    p.meshes.holonomic.paint(p.painter, key, || {
        let points = polyline(t, run.ticks.iter().map(|k| k.position));
        visible_runs(t, &points)
            .iter()
            .flat_map(|run| style::line_shapes(run, Symbol::HolonomicPath.style(), true))
            .collect()
    });
}
