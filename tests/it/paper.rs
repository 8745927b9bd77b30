//! The paper's numbered claims: the design rule, the bound, and tests 1–3.

use apf_core::analysis;
use apf_core::bounds::SaddleBound;
use apf_core::field::{Gaussian, gamma_for_gradient_fraction};
use apf_core::sim::{Model, Outcome, Side, passing_side, side_of};
use apf_core::{DVec2, Scene};
use apf_tests::{analyze_without_onset, preset, run};

/// Section 3: γ_o = 80.35 puts 30% of the peak gradient at R_o = 0.135 + 0.105 + 0.01 = 0.25 m.
#[test]
fn obstacle_gamma_gives_30_percent_of_peak_gradient_at_025_m() {
    let gaussian = Gaussian::new(DVec2::ZERO, 1.0, 80.35);
    let ratio = gaussian.gradient(DVec2::new(0.25, 0.0)).length() / gaussian.peak_gradient();
    assert!((ratio - 0.3).abs() < 1e-4, "ratio {ratio}");
    let gamma = gamma_for_gradient_fraction(0.135 + 0.105 + 0.01, 0.3).expect("defined");
    assert!((gamma - 80.35).abs() < 5e-3, "γ_o = {gamma}");
}

/// Section 3: α_a = 0.266 is 0.8 α̃ for x_a = (0.64, −0.46), x_d = (2.5, 0), σ = 0.5, γ_a = 17.02.
#[test]
fn paper_alpha_is_08_alpha_tilde() {
    let x_prime = DVec2::new(0.64, -0.46).distance(DVec2::new(2.5, 0.0));
    let bound = SaddleBound::new(0.5, x_prime, 17.02).expect("condition (18) holds");
    assert!(
        (0.266 / bound.alpha_tilde - 0.8).abs() < 2e-3,
        "0.266/α̃ = {}",
        0.266 / bound.alpha_tilde
    );
    let report = analyze_without_onset(&preset("paper-test1"));
    let attractor = &report.attractors[0];
    assert!(
        (attractor.alpha - 0.266).abs() < 5e-4,
        "α_a = {}",
        attractor.alpha
    );
    assert_eq!(attractor.condition_8, Some(true));
    assert!(attractor.condition_9 && attractor.condition_18);
}

fn attractor_side(scene: &Scene) -> Side {
    side_of(
        scene.attractors[0].position,
        scene.obstacles[0].position(),
        scene.robot.start,
        scene.goal.position,
    )
    .expect("the attractor is off the line")
}

fn path_side(scene: &Scene, model: Model) -> (Outcome, Option<Side>, Option<f64>) {
    let sim = run(scene, model);
    let side = passing_side(
        sim.ticks.iter().map(|t| t.position),
        &scene.obstacles[0].shape,
        scene.robot.start,
        scene.goal.position,
    );
    (sim.outcome, side, sim.min_clearance)
}

/// Test 1: from y_s = 0.05, 0.10 and 0.15 the robot reaches the goal, passing the obstacle on the
/// attractor's side, without collision.
#[test]
fn test1_passes_on_the_attractor_side() {
    for name in ["paper-test1", "paper-test1-ys010", "paper-test1-ys015"] {
        let scene = preset(name);
        let (outcome, side, clearance) = path_side(&scene, Model::Unicycle);
        assert_eq!(outcome, Outcome::Reached, "{name}");
        assert_eq!(side, Some(attractor_side(&scene)), "{name}");
        assert_eq!(
            side,
            Some(Side::Right),
            "{name}: the attractor is at y = −0.46"
        );
        assert!(clearance.expect("one obstacle") > 0.0, "{name}");
    }
}

/// Test 2: without the attractor, the robot from y_s = 0.05 passes on the other side.
#[test]
fn test2_passes_on_the_other_side() {
    let scene = preset("paper-test2");
    assert!(scene.attractors.is_empty());
    let (outcome, side, clearance) = path_side(&scene, Model::Unicycle);
    assert_eq!(outcome, Outcome::Reached);
    assert_eq!(side, Some(Side::Left));
    assert!(clearance.expect("one obstacle") > 0.0);
    let with_attractor = preset("paper-test1");
    assert_ne!(side, Some(attractor_side(&with_attractor)));
}

/// Test 3: the path changes with α_a. The attractor still guides the robot to its side at
/// 0.4 α̃. The higher α_a, the closer the path passes to the point x̃ where the saddle would
/// appear at α_a = α̃; at 0.9 α̃ the path's sharpest bend lies right there (Figure 12), while at
/// 0.6 and 0.4 α̃ the sharpest bend is the swerve at the obstacle.
#[test]
fn test3_paths_depend_on_alpha() {
    let mut closest_to_x_tilde = Vec::new();
    let mut sharpest_bend_to_x_tilde = Vec::new();
    for name in [
        "paper-test3",
        "paper-test3-alpha060",
        "paper-test3-alpha040",
    ] {
        let scene = preset(name);
        let sim = run(&scene, Model::Unicycle);
        assert_eq!(sim.outcome, Outcome::Reached, "{name}");
        let (_, side, _) = path_side(&scene, Model::Unicycle);
        assert_eq!(side, Some(Side::Right), "{name}");
        let goal = scene.goal.position;
        let attractor = scene.attractors[0].position;
        let x_prime = attractor.distance(goal);
        let bound = SaddleBound::new(scene.goal.sigma, x_prime, scene.attractors[0].gamma)
            .expect("α̃ exists");
        let x_tilde = goal + (attractor - goal) * (bound.x_tilde_prime / x_prime);
        let path: Vec<DVec2> = sim.ticks.iter().map(|t| t.position).collect();
        closest_to_x_tilde.push(
            path.iter()
                .map(|p| p.distance(x_tilde))
                .fold(f64::INFINITY, f64::min),
        );
        // Where the path bends hardest: the vertex whose 2 cm window has the largest curvature.
        let sharpest = path
            .iter()
            .step_by(3)
            .map(|&p| (max_curvature_near(&path, p, 0.02), p))
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .expect("a path");
        sharpest_bend_to_x_tilde.push(sharpest.1.distance(x_tilde));
    }
    let d = &closest_to_x_tilde;
    assert!(
        d[0] < d[1] && d[1] < d[2],
        "closest approach to x̃ per α (0.9, 0.6, 0.4 α̃): {d:?}"
    );
    let s = &sharpest_bend_to_x_tilde;
    assert!(
        s[0] < 0.15,
        "at 0.9 α̃ the sharpest bend is {} m from x̃",
        s[0]
    );
    assert!(
        s[1] > 0.2 && s[2] > 0.2,
        "at 0.6 and 0.4 α̃ the sharpest bends are {s:?} m from x̃"
    );
}

fn max_curvature_near(path: &[DVec2], center: DVec2, radius: f64) -> f64 {
    apf_core::sim::max_curvature(
        path.iter().copied().filter(|p| p.distance(center) < radius),
        1e-3,
    )
}

/// Figure 2b: above α̃ a local minimum appears and the robot is trapped in it.
#[test]
fn above_the_bound_a_local_minimum_traps_the_robot() {
    let scene = preset("paper-fig2b-local-minimum");
    let report = analyze_without_onset(&scene);
    assert_eq!(report.spurious_minima, 1);
    let spurious = report
        .critical_points
        .iter()
        .find(|p| {
            p.kind == analysis::CriticalKind::Minimum && Some(p.position) != report.global_minimum
        })
        .expect("a spurious minimum");
    assert!(spurious.position.distance(scene.attractors[0].position) < 0.4);
    let sim = run(&scene, Model::Unicycle);
    assert_eq!(sim.outcome, Outcome::Stuck);
    assert!(sim.final_position.distance(spurious.position) < 0.2);
    let point = run(&scene, Model::Point);
    assert_eq!(point.outcome, Outcome::Stuck);
    assert!(point.final_position.distance(spurious.position) < 0.05);
}

/// Beyond the paper: two attractors route the robot below two obstacles in a row, a corridor it
/// does not take without them, with every Table 1 check passing and no spurious minimum.
#[test]
fn two_attractors_choose_the_corridor() {
    let scene = preset("corridor-two-attractors");
    let sides = |scene: &Scene| {
        let sim = run(scene, Model::Unicycle);
        assert_eq!(sim.outcome, Outcome::Reached);
        assert!(sim.min_clearance.expect("obstacles") > 0.0);
        scene
            .obstacles
            .iter()
            .map(|o| {
                passing_side(
                    sim.ticks.iter().map(|t| t.position),
                    &o.shape,
                    scene.robot.start,
                    scene.goal.position,
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(sides(&scene), vec![Some(Side::Right), Some(Side::Right)]);
    let mut without = scene.clone();
    without.attractors.clear();
    assert_eq!(sides(&without), vec![Some(Side::Left), Some(Side::Left)]);
    let report = analyze_without_onset(&scene);
    assert_eq!(report.spurious_minima, 0);
    for step in &report.table1 {
        assert_ne!(
            step.status,
            analysis::StepStatus::Fail,
            "step {}: {}",
            step.step,
            step.note
        );
    }
}

#[test]
fn table1_counts_and_flags_are_typed_so_they_are_not_shown_as_decimals() {
    let report = analyze_without_onset(&Scene::paper_default());
    let kind_of = |name: &str| {
        report
            .table1
            .iter()
            .flat_map(|step| &step.values)
            .find(|v| v.name == name)
            .map(|v| (v.kind, v.value))
    };
    assert_eq!(
        kind_of("spurious minima"),
        Some((analysis::ValueKind::Count, Some(0.0)))
    );
    assert_eq!(
        kind_of("crosses U_o*[0]").map(|(kind, _)| kind),
        Some(analysis::ValueKind::Flag)
    );
    assert_eq!(
        kind_of("σ").map(|(kind, _)| kind),
        Some(analysis::ValueKind::Number)
    );
    for value in report.table1.iter().flat_map(|step| &step.values) {
        if value.kind != analysis::ValueKind::Number {
            let v = value.value.expect("counts and flags exist");
            assert_eq!(v, v.round(), "{} = {v} is a whole number", value.name);
            if value.kind == analysis::ValueKind::Flag {
                assert!(
                    v == 0.0 || v == 1.0,
                    "{} = {v} is a yes or a no",
                    value.name
                );
            }
        }
    }
}

/// An attractor strong and close enough to x_d takes the goal's minimum away: the only minimum
/// left is the attractor's, no minimum is "spurious" (it is the global one), yet a robot stops
/// there. Step 11 fails and says where, and the report gives the distance.
#[test]
fn a_global_minimum_off_the_goal_fails_step_11() {
    let mut scene = Scene::paper_default();
    scene.obstacles.clear();
    scene.goal = apf_core::scene::Goal {
        position: DVec2::ZERO,
        sigma: 1.2,
    };
    scene.robot.start = DVec2::new(-4.0, 0.05);
    scene.attractors = vec![apf_core::scene::Attractor {
        position: DVec2::new(-2.0, 0.0),
        gamma: 1.813,
        alpha: Some(1.9),
        alpha_ratio: None,
        attached_to: None,
    }];
    let report = analyze_without_onset(&scene);
    assert_eq!(report.spurious_minima, 0);
    let global = report.global_minimum.expect("a minimum");
    assert!((global.x + 1.29).abs() < 0.01, "{global}");
    let offset = report.global_minimum_offset.expect("an offset");
    assert!((offset - global.length()).abs() < 1e-12);
    let step = &report.table1[10];
    assert_eq!(step.status, analysis::StepStatus::Fail, "{}", step.note);
    assert!(
        step.note.contains("no minimum at the goal"),
        "{}",
        step.note
    );
    let sim = run(&scene, Model::Unicycle);
    assert_eq!(sim.outcome, Outcome::Stuck);
    assert!(sim.final_position.distance(global) < 0.05);
    // The paper's scene keeps its minimum at x_d: step 11 passes, the offset is tiny.
    let paper = analyze_without_onset(&Scene::paper_default());
    assert_eq!(paper.table1[10].status, analysis::StepStatus::Pass);
    assert!(paper.global_minimum_offset.expect("an offset") < 1e-3);
}

/// Two attractors side by side, each at 0.6 α̃ with every condition of the bound holding, make
/// together the minimum that neither makes alone: the interaction is named. With one of them
/// failing condition (8) the bound promises nothing for it, and the minimum is not blamed on the
/// interaction (before, any spurious minimum with every α_a < α̃ was).
#[test]
fn only_a_minimum_the_bound_cannot_explain_is_the_attractors_interaction() {
    let base = preset("paper-test1");
    let mut pair = base.clone();
    let mut second = pair.attractors[0].clone();
    second.position += DVec2::new(0.02, 0.02);
    pair.attractors.push(second);
    for attractor in &mut pair.attractors {
        attractor.alpha_ratio = Some(0.6);
    }
    let report = analyze_without_onset(&pair);
    assert_eq!(report.spurious_minima, 1);
    assert!(report.attractor_interaction);
    assert!(
        report.table1[10]
            .note
            .contains("the bound is derived for one attractor")
    );
    let mut unsafe_one = base.clone();
    let mut second = unsafe_one.attractors[0].clone();
    second.position = DVec2::new(0.64, -0.16);
    unsafe_one.attractors.push(second);
    for attractor in &mut unsafe_one.attractors {
        attractor.alpha_ratio = Some(0.9);
    }
    let report = analyze_without_onset(&unsafe_one);
    assert_eq!(report.attractors[1].condition_8, Some(false));
    assert!(report.spurious_minima > 0);
    assert!(!report.attractor_interaction);
}
