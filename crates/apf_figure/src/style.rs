//! The one style table of the symbols drawn over a scene: each symbol's name in the legends, its
//! shape, fill, stroke, stroke width, dash pattern and casing. The viewer's canvas and the
//! exported figures both draw from [`Symbol::style`] (the viewer through a small adapter to egui
//! types), so a symbol looks the same on screen and on paper, and both legends name it the same.
//!
//! The colours are chosen to read on every colour of the viridis heatmap (dark purple to yellow)
//! and on a white background: markers are filled with colours viridis does not have (white, red,
//! magenta, violet, orange) and outlined in a contrasting colour; the lines that must stay
//! visible everywhere (the paths, the start heading, the saddle's cross) have a dark or light
//! casing under them.
//!
//! Sizes are in pixels (SVG user units in a figure, egui points on the canvas); a marker's
//! geometry is given by [`Shape::polygon`] and [`Shape::segments`], so both draw the same shape.

use apf_core::analysis::CriticalKind;

/// A colour: sRGB bytes with a straight (not premultiplied) alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rgba {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Opacity, 255 opaque.
    pub a: u8,
}

impl Rgba {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b, a: 255 }
    }

    /// A colour with opacity `a` (255 opaque).
    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Self {
        Self { r, g, b, a }
    }

    /// The colour as SVG writes it, `#rrggbb` (the opacity apart, see [`Rgba::opacity`]).
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }

    /// The opacity in [0, 1].
    pub fn opacity(self) -> f64 {
        f64::from(self.a) / 255.0
    }
}

/// The shape of a symbol.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// A line through points of the world (a path, an isoline, a streamline, an axis).
    Line,
    /// The outline of a circle of a world radius (an active region R_o*, R_a*).
    Ring,
    /// A filled circle of a world radius (an obstacle's disc R_c, the robot's footprint).
    Disc,
    /// A five-pointed star of outer radius [`Style::size`].
    Star,
    /// A circle of radius [`Style::size`].
    Circle,
    /// A square on its corner, half-diagonal [`Style::size`].
    Diamond,
    /// An upright square of half-side [`Style::size`].
    Square,
    /// A triangle pointing up, circumradius [`Style::size`].
    Triangle,
    /// A diagonal cross (×), half-width [`Style::size`].
    Cross,
    /// A bar across a line, half-length [`Style::size`]; drawn upright in a legend.
    Tick,
}

impl Shape {
    /// The vertices of a filled marker about the origin, in pixels with y down: the star, the
    /// diamond, the square and the triangle; empty for the other shapes. The star is not convex:
    /// fill it as the triangles from its centre to each edge.
    pub fn polygon(self, size: f64) -> Vec<[f64; 2]> {
        match self {
            Self::Star => (0..10)
                .map(|k| {
                    let angle =
                        std::f64::consts::FRAC_PI_2 + f64::from(k) * std::f64::consts::PI / 5.0;
                    let radius = if k % 2 == 0 { size } else { 0.45 * size };
                    [radius * angle.cos(), -radius * angle.sin()]
                })
                .collect(),
            Self::Diamond => vec![[0.0, -size], [size, 0.0], [0.0, size], [-size, 0.0]],
            Self::Square => vec![[-size, -size], [size, -size], [size, size], [-size, size]],
            Self::Triangle => vec![
                [0.0, -size],
                [0.866 * size, 0.5 * size],
                [-0.866 * size, 0.5 * size],
            ],
            Self::Line | Self::Ring | Self::Disc | Self::Circle | Self::Cross | Self::Tick => {
                Vec::new()
            }
        }
    }

    /// The strokes of a marker drawn as segments about the origin, in pixels with y down: the
    /// cross's two diagonals, the tick's upright bar; empty for the other shapes.
    pub fn segments(self, size: f64) -> Vec<[[f64; 2]; 2]> {
        match self {
            Self::Cross => vec![
                [[-size, -size], [size, size]],
                [[-size, size], [size, -size]],
            ],
            Self::Tick => vec![[[0.0, -size], [0.0, size]]],
            _ => Vec::new(),
        }
    }

    /// Whether the symbol is a line or a ring, whose legend swatch is a short stroke.
    pub fn is_stroke(self) -> bool {
        matches!(self, Self::Line | Self::Ring)
    }
}

/// A dash pattern: `on` pixels drawn, `off` pixels left out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dash {
    /// The length of a dash.
    pub on: f32,
    /// The gap after it.
    pub off: f32,
}

/// A wider stroke drawn under a symbol's own, so that it reads on any background.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Casing {
    /// Its colour.
    pub color: Rgba,
    /// Its width, in pixels (wider than the stroke it lies under).
    pub width: f32,
}

/// How one symbol is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// The name in both legends (and the start of the canvas tooltips).
    pub name: &'static str,
    /// The shape.
    pub shape: Shape,
    /// A marker's size in pixels (see [`Shape`]); 0 for the world-sized shapes and the lines.
    pub size: f32,
    /// The fill, for the filled shapes.
    pub fill: Option<Rgba>,
    /// The stroke: a line's colour, a marker's outline.
    pub stroke: Rgba,
    /// The stroke's width in pixels.
    pub width: f32,
    /// The stroke's dash pattern; `None` for a solid stroke.
    pub dash: Option<Dash>,
    /// A casing under the stroke.
    pub casing: Option<Casing>,
    /// The stroke to use where no heatmap lies under the symbol (a white background), when the
    /// stroke over the heatmap would not read there.
    pub stroke_on_white: Option<Rgba>,
}

impl Style {
    /// A filled shape's style as a line along its outline, draped on a surface where a fill
    /// would cover what rises inside it (an obstacle's peak): the fill's colour as the line,
    /// 2 px wide, on a 4 px casing of the outline's colour. A surface figure and the 3D view
    /// draw an obstacle's body R_c so.
    pub fn as_draped_outline(&self) -> Self {
        Self {
            shape: Shape::Line,
            fill: None,
            stroke: self.fill.unwrap_or(self.stroke),
            width: 2.0,
            casing: Some(Casing {
                color: self.stroke,
                width: 4.0,
            }),
            ..*self
        }
    }

    /// The stroke over the heatmap, or over a white background when `heatmap` is false.
    pub fn stroke_over(&self, heatmap: bool) -> Rgba {
        match self.stroke_on_white {
            Some(plain) if !heatmap => plain,
            _ => self.stroke,
        }
    }
}

/// Every symbol drawn over a scene, in the order the legends list them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Symbol {
    /// The goal x_d.
    Goal,
    /// The start x_s, with the start heading.
    Start,
    /// An obstacle's disc R_c about x_o.
    Obstacle,
    /// An obstacle's active region R_o* (eq. 3).
    ObstacleActiveRegion,
    /// The way a moving obstacle goes during the run (beyond the paper).
    ObstacleTrajectory,
    /// A local attractor x_a.
    Attractor,
    /// An attractor's active region R_a* (eq. 6).
    AttractorActiveRegion,
    /// An attractor's x' axis, from the goal through the attractor.
    AttractorAxis,
    /// The tangency point x̃' on the x' axis (eq. 19).
    TangencyPoint,
    /// The unicycle's path.
    UnicyclePath,
    /// The holonomic point's path.
    HolonomicPath,
    /// The robot's footprint at the playback time (the canvas only).
    Robot,
    /// The robot's sensing range about it at the playback time (the canvas only).
    SensingRange,
    /// A ring on each obstacle the robot senses at the playback time (the canvas only).
    SensedObstacle,
    /// A streamline of −∇U_t.
    Streamline,
    /// An isoline of U_t.
    Isoline,
    /// The global minimum of U_t.
    GlobalMinimum,
    /// A minimum other than the global one.
    SpuriousMinimum,
    /// A saddle of U_t.
    Saddle,
    /// A maximum of U_t.
    Maximum,
    /// A degenerate critical point.
    Degenerate,
}

const BLACK: Rgba = Rgba::rgb(0, 0, 0);
const WHITE: Rgba = Rgba::rgb(255, 255, 255);
/// The red of the obstacles' active regions, the spurious minimum and the saddle: what goes
/// wrong.
const RED: Rgba = Rgba::rgb(255, 48, 48);
/// The magenta of the attractors and what belongs to them.
const MAGENTA: Rgba = Rgba::rgb(255, 64, 200);
/// The orange of the unicycle's path.
const ORANGE: Rgba = Rgba::rgb(255, 128, 0);
/// The cyan of the robot's sensing.
const SENSING_CYAN: Rgba = Rgba::rgb(90, 220, 255);

/// A marker: a fixed-size shape, filled and outlined, no dash, no casing.
const fn marker(
    name: &'static str,
    shape: Shape,
    size: f32,
    fill: Rgba,
    stroke: Rgba,
    width: f32,
) -> Style {
    Style {
        name,
        shape,
        size,
        fill: Some(fill),
        stroke,
        width,
        dash: None,
        casing: None,
        stroke_on_white: None,
    }
}

/// A stroke: a line or a ring, without fill.
const fn stroke(
    name: &'static str,
    shape: Shape,
    color: Rgba,
    width: f32,
    dash: Option<Dash>,
) -> Style {
    Style {
        name,
        shape,
        size: 0.0,
        fill: None,
        stroke: color,
        width,
        dash,
        casing: None,
        stroke_on_white: None,
    }
}

/// Every symbol's style, in the order of [`Symbol`].
const STYLES: [Style; Symbol::ALL.len()] = [
    // The goal sits at the bottom of the bowl (dark purple): a white star, outlined in black.
    marker("goal x_d", Shape::Star, 10.0, WHITE, BLACK, 1.2),
    // The start: a white disc outlined in black; its heading line is black on a white casing.
    Style {
        casing: Some(Casing {
            color: WHITE,
            width: 4.0,
        }),
        ..marker("start x_s", Shape::Circle, 6.0, WHITE, BLACK, 2.0)
    },
    // A dark disc with a white outline reads on yellow and on purple alike.
    marker(
        "obstacle x_o, R_c",
        Shape::Disc,
        0.0,
        Rgba::new(40, 40, 40, 235),
        WHITE,
        1.5,
    ),
    stroke(
        "active region R_o*",
        Shape::Ring,
        RED,
        1.6,
        Some(Dash { on: 7.0, off: 5.0 }),
    ),
    // Faint: where the obstacle will be, under what is there now.
    Style {
        stroke_on_white: Some(Rgba::new(70, 70, 70, 150)),
        ..stroke(
            "moving obstacle's way",
            Shape::Line,
            Rgba::new(255, 255, 255, 110),
            1.5,
            Some(Dash { on: 5.0, off: 5.0 }),
        )
    },
    marker(
        "local attractor x_a",
        Shape::Diamond,
        7.0,
        MAGENTA,
        BLACK,
        1.0,
    ),
    stroke(
        "active region R_a*",
        Shape::Ring,
        MAGENTA,
        1.8,
        Some(Dash { on: 2.0, off: 4.0 }),
    ),
    stroke(
        "x' axis (goal to attractor)",
        Shape::Line,
        Rgba::new(255, 64, 200, 200),
        1.0,
        Some(Dash { on: 5.0, off: 5.0 }),
    ),
    Style {
        size: 7.0,
        casing: Some(Casing {
            color: WHITE,
            width: 4.0,
        }),
        ..stroke("tangency point (eq. 19)", Shape::Tick, MAGENTA, 2.0, None)
    },
    Style {
        casing: Some(Casing {
            color: Rgba::new(0, 0, 0, 150),
            width: 4.6,
        }),
        ..stroke("unicycle path", Shape::Line, ORANGE, 2.6, None)
    },
    Style {
        casing: Some(Casing {
            color: Rgba::new(0, 0, 0, 110),
            width: 3.2,
        }),
        ..stroke(
            "holonomic path",
            Shape::Line,
            Rgba::rgb(255, 205, 140),
            1.4,
            Some(Dash { on: 6.0, off: 3.0 }),
        )
    },
    Style {
        fill: Some(Rgba::new(255, 128, 0, 70)),
        ..stroke("robot at time t", Shape::Disc, ORANGE, 1.5, None)
    },
    // Cyan, a colour no other symbol uses: what the robot can see.
    stroke(
        "sensing range",
        Shape::Ring,
        SENSING_CYAN,
        1.5,
        Some(Dash { on: 6.0, off: 4.0 }),
    ),
    stroke("obstacle sensed", Shape::Ring, SENSING_CYAN, 2.5, None),
    // Dark, so that they read on the heatmap's light colours and on white.
    stroke(
        "streamline of −∇U_t",
        Shape::Line,
        Rgba::new(20, 20, 20, 140),
        0.9,
        None,
    ),
    // White over the heatmap, whose colours they follow; grey on white.
    Style {
        stroke_on_white: Some(Rgba::rgb(85, 85, 85)),
        ..stroke(
            "isoline of U_t",
            Shape::Line,
            Rgba::new(255, 255, 255, 150),
            1.0,
            None,
        )
    },
    // A ring, so that the goal's star shows inside it where the two coincide (as they should).
    Style {
        size: 9.0,
        casing: Some(Casing {
            color: BLACK,
            width: 4.5,
        }),
        ..stroke(
            "global minimum",
            Shape::Circle,
            Rgba::rgb(0, 210, 255),
            2.5,
            None,
        )
    },
    marker("spurious minimum", Shape::Circle, 6.0, RED, WHITE, 2.0),
    Style {
        casing: Some(Casing {
            color: WHITE,
            width: 5.0,
        }),
        ..Style {
            size: 6.0,
            ..stroke("saddle", Shape::Cross, RED, 3.0, None)
        }
    },
    marker(
        "maximum",
        Shape::Triangle,
        8.0,
        Rgba::rgb(170, 60, 255),
        WHITE,
        1.5,
    ),
    Style {
        casing: Some(Casing {
            color: BLACK,
            width: 4.0,
        }),
        ..Style {
            size: 5.0,
            ..stroke("degenerate point", Shape::Square, WHITE, 2.0, None)
        }
    },
];

impl Symbol {
    /// Every symbol, in the order the legends list them.
    pub const ALL: [Self; 21] = [
        Self::Goal,
        Self::Start,
        Self::Obstacle,
        Self::ObstacleActiveRegion,
        Self::ObstacleTrajectory,
        Self::Attractor,
        Self::AttractorActiveRegion,
        Self::AttractorAxis,
        Self::TangencyPoint,
        Self::UnicyclePath,
        Self::HolonomicPath,
        Self::Robot,
        Self::SensingRange,
        Self::SensedObstacle,
        Self::Streamline,
        Self::Isoline,
        Self::GlobalMinimum,
        Self::SpuriousMinimum,
        Self::Saddle,
        Self::Maximum,
        Self::Degenerate,
    ];

    /// How the symbol is drawn.
    pub fn style(self) -> &'static Style {
        &STYLES[self as usize]
    }

    /// Its name in the legends.
    pub fn name(self) -> &'static str {
        self.style().name
    }

    /// The symbol of a critical point of `kind`: minima split into the global one (`global`)
    /// and the spurious ones.
    pub fn critical_point(kind: CriticalKind, global: bool) -> Self {
        match kind {
            CriticalKind::Minimum if global => Self::GlobalMinimum,
            CriticalKind::Minimum => Self::SpuriousMinimum,
            CriticalKind::Saddle => Self::Saddle,
            CriticalKind::Maximum => Self::Maximum,
            CriticalKind::Degenerate => Self::Degenerate,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_in_the_order_of_the_symbols_and_names_each_once() {
        for (k, symbol) in Symbol::ALL.iter().enumerate() {
            assert_eq!(*symbol as usize, k, "{symbol:?}");
        }
        let mut names: Vec<&str> = Symbol::ALL.iter().map(|s| s.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), Symbol::ALL.len(), "names are unique");
        for symbol in Symbol::ALL {
            let style = symbol.style();
            assert!(style.width > 0.0, "{symbol:?}");
            let fillable = !style.shape.polygon(1.0).is_empty()
                || matches!(style.shape, Shape::Circle | Shape::Disc);
            assert!(fillable || style.fill.is_none(), "{symbol:?}");
            assert_eq!(
                style.size > 0.0,
                !matches!(style.shape, Shape::Line | Shape::Ring | Shape::Disc),
                "{symbol:?}"
            );
            if let Some(casing) = style.casing {
                assert!(casing.width > style.width, "{symbol:?}");
            }
        }
        assert_eq!(Symbol::Goal.style().shape, Shape::Star);
        assert_eq!(Rgba::rgb(255, 0, 16).hex(), "#ff0010");
    }
}
