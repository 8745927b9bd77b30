//! The parameters section: σ, s_ε, each obstacle (position, R_c, β_o, γ_o, with the paper's
//! design rule for γ_o) and each attractor (position, α_a, γ_a). Each control shows its symbol,
//! its equation number and a one-line tooltip; values can be dragged or typed exactly.

use apf_core::Shape;
use apf_core::field::gamma_for_gradient_fraction;

use std::ops::RangeInclusive;

use super::Panel;
use super::widgets::{group as undo_group, number};
use crate::command::{CommandQueue, DocumentCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;
use crate::history::EditGroup;
use crate::math_text::{MathLabel, body_text, widget_text};
use crate::session::Selection;

/// One numeric control: its label, its tooltip, the value, the drag step and the range.
type Row<'a> = (&'static str, &'a str, &'a mut f64, f64, RangeInclusive<f64>);

/// The range of any coordinate, in metres.
const COORDINATE: RangeInclusive<f64> = -1e4..=1e4;

/// Shows the rows; the last one changed names the undo group (one group per widget).
fn rows(ui: &mut egui::Ui, group: &mut Option<EditGroup>, rows: Vec<Row<'_>>) {
    for (label, tooltip, value, speed, range) in rows {
        if let Some((edited, response)) = number(ui, label, tooltip, *value, speed, range) {
            *value = edited;
            *group = undo_group(&response);
        }
    }
}

/// An element's title with its delete button; returns whether the button was clicked.
fn element_header(ui: &mut egui::Ui, title: String) -> bool {
    ui.separator();
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new(title).strong());
        ui.small_button("delete").clicked()
    })
    .inner
}

/// The parameters section.
pub struct ParametersPanel;

impl Panel for ParametersPanel {
    fn title(&self) -> &'static str {
        "Parameters"
    }

    fn default_open(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        parameters(ui, ctx, commands);
    }
}

/// Shows the section; edits become document edits grouped by widget.
fn parameters(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
    let mut scene = ctx.scene().clone();
    let mut group = None;
    goal_rows(ui, &mut group, &mut scene);
    let mut delete = None;
    for (i, obstacle) in scene.obstacles.iter_mut().enumerate() {
        if obstacle_rows(ui, &mut group, i, obstacle) {
            delete = Some(Selection::Obstacle(i));
        }
    }
    design_rule(ui, ctx, &scene, commands);
    let obstacles = scene.obstacles.len();
    for (i, attractor) in scene.attractors.iter_mut().enumerate() {
        if attractor_rows(ui, &mut group, i, attractor, obstacles) {
            delete = Some(Selection::Attractor(i));
        }
    }
    if let Some(selection) = delete {
        commands.push(DocumentCommand::edit(DocumentEdit::Remove(
            selection.element(),
        )));
    } else if group.is_some() {
        commands.push(DocumentCommand::Edit {
            edit: DocumentEdit::Replace(Box::new(scene)),
            group,
        });
    }
}

/// The goal, σ and s_ε.
fn goal_rows(ui: &mut egui::Ui, group: &mut Option<EditGroup>, scene: &mut apf_core::Scene) {
    ui.label(egui::RichText::new("Goal").strong());
    rows(
        ui,
        group,
        vec![
            (
                "x_d.x",
                "The goal (global attractor) x_d, x in metres",
                &mut scene.goal.position.x,
                0.01,
                COORDINATE,
            ),
            (
                "x_d.y",
                "The goal x_d, y in metres",
                &mut scene.goal.position.y,
                0.01,
                COORDINATE,
            ),
            (
                "σ  (1)",
                "Gain of the goal's quadratic bowl U_d = σ/2 ‖x − x_d‖², eq. (1)",
                &mut scene.goal.sigma,
                0.01,
                // The scene's own range: a file can hold σ up to 10⁶, so the field takes it too.
                apf_core::scene::SIGMA_RANGE.0..=apf_core::scene::SIGMA_RANGE.1,
            ),
            (
                "s_ε  (3), (6)",
                "Zero threshold: |∇U| below s_ε counts as zero; it defines R_o* and R_a*",
                &mut scene.zero_threshold,
                0.001,
                1e-9..=10.0,
            ),
        ],
    );
}

/// Obstacle `i`: x_o (a wall's or polygon's anchor, which moves it whole), R_c (the half-thickness
/// or margin), β_o, γ_o. Returns whether its delete button was clicked.
fn obstacle_rows(
    ui: &mut egui::Ui,
    group: &mut Option<EditGroup>,
    i: usize,
    o: &mut apf_core::Obstacle,
) -> bool {
    let (title, what, radius_label, radius_tip) = match o.shape {
        Shape::Disc(_) => (
            format!("Obstacle o{i}"),
            "The obstacle's centre x_o",
            "R_c",
            "The physical radius of the obstacle's disc, in metres",
        ),
        Shape::Wall(_) => (
            format!("Wall o{i}"),
            "The wall's midpoint (moves the whole wall; drag its ends on the canvas)",
            "half-thickness",
            "The wall's half-thickness: its body is the segment grown by it, in metres",
        ),
        Shape::Polygon(_) => (
            format!("Polygon o{i}"),
            "The mean of the polygon's vertices (moves it whole; drag its vertices on the canvas)",
            "margin",
            "The polygon's margin: its body is the polygon grown by it, in metres",
        ),
    };
    let delete = element_header(ui, title);
    let before = o.position();
    let mut anchor = before;
    let x_tip = format!("{what}, x in metres");
    let y_tip = format!("{what}, y in metres");
    rows(
        ui,
        group,
        vec![
            ("x_o.x", &x_tip, &mut anchor.x, 0.01, COORDINATE),
            ("x_o.y", &y_tip, &mut anchor.y, 0.01, COORDINATE),
        ],
    );
    if anchor != before {
        o.shape = match o.shape {
            Shape::Disc(_) => Shape::Disc(anchor),
            ref shape => shape.translated(anchor - before),
        };
    }
    rows(
        ui,
        group,
        vec![
            (radius_label, radius_tip, &mut o.radius, 0.005, 0.0..=1e3),
            (
                "β_o  (2)",
                "The peak of the obstacle's Gaussian U_o = β_o e^{−γ_o/2 ‖x − x_o‖²}, eq. (2)",
                &mut o.beta,
                0.01,
                1e-6..=1e3,
            ),
            (
                "γ_o  (2)",
                "The decay of the obstacle's Gaussian, in 1/m², eq. (2)",
                &mut o.gamma,
                0.1,
                1e-6..=1e6,
            ),
        ],
    );
    motion_rows(ui, group, o);
    delete
}

/// Whether and how the obstacle moves: a velocity (typed here), or waypoints (their speed typed
/// here; the way itself comes from the scene file).
fn motion_rows(ui: &mut egui::Ui, group: &mut Option<EditGroup>, o: &mut apf_core::Obstacle) {
    use apf_core::motion::Motion;
    let mut moves = o.motion.is_some();
    let toggle = ui.checkbox(&mut moves, "moves").on_hover_text(
        "Let the obstacle move (beyond the paper): the timeline then plays the world and the \
         field is drawn at its time",
    );
    if toggle.changed() {
        o.motion = moves.then_some(Motion::Velocity(apf_core::DVec2::new(0.0, 0.05)));
        *group = undo_group(&toggle);
    }
    match &mut o.motion {
        Some(Motion::Velocity(velocity)) => rows(
            ui,
            group,
            vec![
                (
                    "v.x",
                    "The obstacle's velocity, x in m/s",
                    &mut velocity.x,
                    0.005,
                    -10.0..=10.0,
                ),
                (
                    "v.y",
                    "The obstacle's velocity, y in m/s",
                    &mut velocity.y,
                    0.005,
                    -10.0..=10.0,
                ),
            ],
        ),
        Some(Motion::Waypoints {
            points,
            speed,
            looped,
        }) => {
            let tip = format!("The speed along its {} waypoints, in m/s", points.len());
            let way = format!(
                "along {} waypoints{} (the canvas draws the way; the scene file sets it)",
                points.len(),
                if *looped { ", round and round" } else { "" }
            );
            rows(ui, group, vec![("speed", &tip, speed, 0.005, 1e-3..=10.0)]);
            ui.weak(way);
        }
        None => {}
    }
}

/// Attractor `i`: x_a, γ_a, its intensity in the form the scene gives it (α_a/α̃ or α_a) and
/// the obstacle it moves with, of the scene's `obstacles`. Returns whether its delete button
/// was clicked.
fn attractor_rows(
    ui: &mut egui::Ui,
    group: &mut Option<EditGroup>,
    i: usize,
    a: &mut apf_core::Attractor,
    obstacles: usize,
) -> bool {
    let delete = element_header(ui, format!("Attractor a{i}"));
    let mut fields: Vec<Row<'_>> = vec![
        (
            "x_a.x",
            "The local attractor x_a, x in metres",
            &mut a.position.x,
            0.01,
            COORDINATE,
        ),
        (
            "x_a.y",
            "The local attractor x_a, y in metres",
            &mut a.position.y,
            0.01,
            COORDINATE,
        ),
        (
            "γ_a  (5)",
            "The width parameter of the attractor's Gaussian, in 1/m², eq. (5)",
            &mut a.gamma,
            0.1,
            1e-6..=1e6,
        ),
    ];
    // A valid scene gives exactly one of the two.
    if let Some(ratio) = a.alpha_ratio.as_mut() {
        fields.push((
            "α_a/α̃  (20)",
            "The depth as a fraction of the bound α̃ of eq. (20)",
            ratio,
            0.01,
            0.0..=100.0,
        ));
    } else if let Some(alpha) = a.alpha.as_mut() {
        fields.push((
            "α_a  (5)",
            "The depth of the attractor's negative Gaussian, eq. (5)",
            alpha,
            0.001,
            0.0..=1e3,
        ));
    }
    rows(ui, group, fields);
    if obstacles > 0 {
        let name = |k: Option<usize>| k.map_or("nothing (still)".to_owned(), |k| format!("o{k}"));
        let before = a.attached_to;
        let combo = ui
            .horizontal(|ui| {
                let label = ui.label("moves with");
                egui::ComboBox::from_id_salt(("attached_to", i))
                    .selected_text(name(a.attached_to))
                    .show_ui(ui, |ui| {
                        for choice in std::iter::once(None).chain((0..obstacles).map(Some)) {
                            ui.selectable_value(&mut a.attached_to, choice, name(choice));
                        }
                    })
                    .response
                    .labelled_by(label.id)
            })
            .inner
            .on_hover_text(
                "The obstacle this attractor rides on (beyond the paper): it keeps its offset \
                 from it and its α_a of t = 0",
            );
        if a.attached_to != before {
            *group = undo_group(&combo);
        }
    }
    delete
}

/// The paper's design rule for γ_o (appendix A2): R and p are settings; the result applies to
/// the selected obstacle.
fn design_rule(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    scene: &apf_core::Scene,
    commands: &mut CommandQueue,
) {
    ui.separator();
    ui.add(MathLabel::new("Design rule for γ_o (A2)").strong())
        .on_hover_text(body_text(
            ui,
            "Choose γ_o so that |∇U_o| at distance R from the centre is p % of its peak; the \
             paper gets 80.35 from 30 % at 0.25 m",
        ));
    let mut settings = ctx.settings.clone();
    if let Some((r, _)) = number(
        ui,
        "R",
        "The distance from the obstacle centre, in metres",
        settings.design_distance,
        0.005,
        1e-4..=100.0,
    ) {
        settings.design_distance = r;
    }
    if let Some((p, _)) = number(
        ui,
        "p [%]",
        "|∇U_o|(R) as a percentage of max |∇U_o|",
        settings.design_percent,
        0.5,
        0.01..=100.0,
    ) {
        settings.design_percent = p;
    }
    match gamma_for_gradient_fraction(settings.design_distance, settings.design_percent / 100.0) {
        Some(gamma) => {
            let target = match ctx.session.selection {
                Some(Selection::Obstacle(i)) => Some(i),
                _ if scene.obstacles.len() == 1 => Some(0),
                _ => None,
            };
            ui.horizontal(|ui| {
                ui.label(widget_text(
                    &format!("γ_o = {gamma:.4}"),
                    &egui::TextStyle::Monospace.resolve(ui.style()),
                ));
                let label = target.map_or("select an obstacle".to_owned(), |i| {
                    format!("apply to o{i}")
                });
                if ui
                    .add_enabled(target.is_some(), egui::Button::new(label))
                    .clicked()
                    && let Some(i) = target
                {
                    let mut applied = ctx.scene().clone();
                    if let Some(o) = applied.obstacles.get_mut(i) {
                        o.gamma = gamma;
                    }
                    commands.push(DocumentCommand::edit(DocumentEdit::Replace(Box::new(
                        applied,
                    ))));
                }
            });
        }
        None => {
            ui.add(
                MathLabel::new("No γ_o: R must be > 0 and 0 < p ≤ 100.")
                    .color(ui.visuals().weak_text_color()),
            );
        }
    }
    if settings != *ctx.settings {
        commands.push(settings);
    }
}
