//! The holonomic point's path, for comparison with the unicycle's, drawn from the style table.

use apf_figure::style::Symbol;

use super::shapes::{any_on_screen, polyline};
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
    let points = polyline(
        p.t,
        p.outputs
            .simulation(apf_core::sim::Model::Point)
            .ticks
            .iter()
            .map(|k| k.position),
    );
    style::line(p.painter, &points, Symbol::HolonomicPath.style(), true);
}
