//! The design canvas: the structure to scale, animated, with draggable
//! handles for the ring radius, the strip thickness, each hinge position and
//! each strut attachment.
//!
//! Geometry flows one way: the design and the mechanism it generates, plus a
//! configuration q, become a plain [`Scene`] for the renderer. A handle's
//! drag becomes a candidate design; the app accepts it only if it validates
//! and solves.

use std::f64::consts::PI;

use eframe::egui::{self, Align2, FontId, Pos2, Rect, Sense, Stroke};
use nalgebra::DVector;

use super::theme::{self, Palette, stress_color};
use crate::analysis::segment_distance;
use crate::design::{Design, StrutEnd};
use crate::mechanism::{BodyRole, Mechanism};
use crate::render::{Disc, Scene, Segment, View};

/// Which end of a strut.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum End {
    /// `from`.
    From,
    /// `to`.
    To,
}

impl End {
    /// The end's key in a design file: `from` or `to`.
    pub fn key(self) -> &'static str {
        match self {
            End::From => "from",
            End::To => "to",
        }
    }
}

/// A draggable handle on the canvas.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Handle {
    /// Ring radius: drag radially.
    RingRadius,
    /// Strip thickness: drag radially; 0.1 R outward doubles it.
    StripThickness,
    /// A wing's root on the ring: drag along the ring.
    WingRoot(usize),
    /// A strut end on the ring: drag along the ring.
    StrutRing(usize, End),
    /// A strut end on a wing: drag along the wing.
    StrutWing(usize, End),
}

impl Handle {
    /// What the handle changes, for tooltips and accessibility.
    pub fn label(self) -> String {
        match self {
            Handle::RingRadius => "ring radius handle".to_owned(),
            Handle::StripThickness => "strip thickness handle".to_owned(),
            Handle::WingRoot(i) => format!("wing {i} hinge handle"),
            Handle::StrutRing(i, _) => format!("strut {i} ring end handle"),
            Handle::StrutWing(i, _) => format!("strut {i} wing end handle"),
        }
    }
}

fn end_of(design: &Design, strut: usize, end: End) -> Option<&StrutEnd> {
    design.struts.get(strut).map(|s| match end {
        End::From => &s.from,
        End::To => &s.to,
    })
}

/// Strut `strut`'s end `end` in `design`, to be changed.
pub(super) fn end_of_mut(design: &mut Design, strut: usize, end: End) -> Option<&mut StrutEnd> {
    design.struts.get_mut(strut).map(|s| match end {
        End::From => &mut s.from,
        End::To => &mut s.to,
    })
}

/// Rest position (m) of each handle of `design`.
pub fn handles(design: &Design) -> Vec<(Handle, [f64; 2])> {
    let mut out = vec![
        (Handle::RingRadius, design.ring_point(0.0)),
        (Handle::StripThickness, design.ring_point(PI)),
    ];
    for (i, w) in design.wings.iter().enumerate() {
        out.push((Handle::WingRoot(i), design.ring_point(w.ring_angle)));
    }
    for (i, s) in design.struts.iter().enumerate() {
        for (end, e) in [(End::From, &s.from), (End::To, &s.to)] {
            let Some(p) = design.strut_end_point(e) else {
                continue;
            };
            let h = match e {
                StrutEnd::Ring { .. } => Handle::StrutRing(i, end),
                StrutEnd::Wing { .. } => Handle::StrutWing(i, end),
            };
            out.push((h, p));
        }
    }
    out
}

/// The mirror symmetries about the axes and their product (a half turn),
/// acting on ring angles.
const SYMMETRIES: [fn(f64) -> f64; 3] = [
    |a| PI - a, // mirror in the y axis (left-right)
    |a| -a,     // mirror in the x axis (up-down)
    |a| a + PI, // both
];

/// `a` wrapped to (−π, π].
fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI { w - 2.0 * PI } else { w }
}

fn same_angle(a: f64, b: f64) -> bool {
    let d = (a - b).rem_euclid(2.0 * PI);
    d < 1e-6 || 2.0 * PI - d < 1e-6
}

/// `design` with `handle` dragged to the world point `to` (m), starting from
/// `start` (the design when the drag began, whose images under the plane's
/// mirror symmetries follow when `symmetric`). The result is not validated.
pub fn dragged(
    start: &Design,
    handle: Handle,
    from: [f64; 2],
    to: [f64; 2],
    symmetric: bool,
) -> Design {
    let mut d = start.clone();
    let angle = to[1].atan2(to[0]);
    match handle {
        Handle::RingRadius => d.ring.radius = to[0].hypot(to[1]),
        Handle::StripThickness => {
            let r0 = from[0].hypot(from[1]);
            let delta = to[0].hypot(to[1]) - r0;
            d.ring.thickness = start.ring.thickness * 2f64.powf(delta / (0.1 * start.ring.radius));
        }
        Handle::WingRoot(i) => {
            let Some(old) = start.wings.get(i).map(|w| w.ring_angle) else {
                return d;
            };
            if let Some(w) = d.wings.get_mut(i) {
                w.ring_angle = angle;
            }
            if symmetric {
                for (j, w) in start.wings.iter().enumerate() {
                    for t in SYMMETRIES {
                        if j != i && same_angle(w.ring_angle, t(old)) {
                            d.wings[j].ring_angle = wrap(t(angle));
                        }
                    }
                }
            }
        }
        Handle::StrutRing(i, end) => {
            let Some(&StrutEnd::Ring { angle: old }) = end_of(start, i, end) else {
                return d;
            };
            if let Some(StrutEnd::Ring { angle: a }) = end_of_mut(&mut d, i, end) {
                *a = angle;
            }
            if symmetric {
                for (j, s) in start.struts.iter().enumerate() {
                    for (e, se) in [(End::From, &s.from), (End::To, &s.to)] {
                        if let StrutEnd::Ring { angle: b } = *se {
                            for t in SYMMETRIES {
                                if (j, e) != (i, end)
                                    && same_angle(b, t(old))
                                    && let Some(StrutEnd::Ring { angle: a }) =
                                        end_of_mut(&mut d, j, e)
                                {
                                    *a = wrap(t(angle));
                                }
                            }
                        }
                    }
                }
            }
        }
        Handle::StrutWing(i, end) => {
            let Some(&StrutEnd::Wing {
                wing,
                position: old,
                ..
            }) = end_of(start, i, end)
            else {
                return d;
            };
            let (Some(mount), Some(root)) = (start.wings.get(wing), start.wing_root(wing)) else {
                return d;
            };
            let position = mount.side.sign() * (to[0] - root[0]);
            if let Some(StrutEnd::Wing { position: p, .. }) = end_of_mut(&mut d, i, end) {
                *p = position;
            }
            if symmetric {
                for (j, s) in start.struts.iter().enumerate() {
                    for (e, se) in [(End::From, &s.from), (End::To, &s.to)] {
                        if let StrutEnd::Wing {
                            wing: w2,
                            position: p2,
                            ..
                        } = *se
                            && (j, e) != (i, end)
                            && w2 != wing
                            && (p2 - old).abs() < 1e-9
                            && let Some(m2) = start.wings.get(w2)
                            && SYMMETRIES
                                .iter()
                                .any(|t| same_angle(m2.ring_angle, t(mount.ring_angle)))
                            && let Some(StrutEnd::Wing { position: p, .. }) =
                                end_of_mut(&mut d, j, e)
                        {
                            *p = position;
                        }
                    }
                }
            }
        }
    }
    d
}

/// Smallest and largest zoom over the fitted view.
const ZOOM_RANGE: std::ops::RangeInclusive<f64> = 0.25..=400.0;

/// How the designer zoomed and panned the canvas, over the view that fits
/// the structure ([`fit_view`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CanvasZoom {
    /// Screen scale over the fitted one (1: fitted).
    pub zoom: f64,
    /// World point at the canvas's centre, m.
    pub centre: [f64; 2],
}

impl Default for CanvasZoom {
    /// The fitted view.
    fn default() -> Self {
        CanvasZoom {
            zoom: 1.0,
            centre: [0.0, 0.0],
        }
    }
}

impl CanvasZoom {
    /// The view it makes of the `fitted` one.
    pub fn apply(&self, fitted: &View) -> View {
        View {
            rect: fitted.rect,
            centre: self.centre,
            points_per_metre: fitted.points_per_metre * self.zoom,
        }
    }

    /// Zooms by `factor` (within [`ZOOM_RANGE`]) about the screen point
    /// `at`, which keeps the world point under it.
    pub fn zoom_about(&mut self, fitted: &View, factor: f64, at: Pos2) {
        let world = self.apply(fitted).to_world(at);
        self.zoom = (self.zoom * factor).clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end());
        let ppm = fitted.points_per_metre * self.zoom;
        let c = fitted.rect.center();
        self.centre = [
            world[0] - f64::from(at.x - c.x) / ppm,
            world[1] + f64::from(at.y - c.y) / ppm,
        ];
    }

    /// Moves the structure on screen by `delta` points.
    pub fn pan(&mut self, fitted: &View, delta: egui::Vec2) {
        let ppm = fitted.points_per_metre * self.zoom;
        self.centre[0] -= f64::from(delta.x) / ppm;
        self.centre[1] += f64::from(delta.y) / ppm;
    }
}

/// The view that fits `design` into `rect`.
pub fn fit_view(design: &Design, rect: Rect) -> View {
    let extent = (design.ring.radius
        + if design.wings.is_empty() {
            0.0
        } else {
            design.wing.span
        })
        * 1.12;
    let size = f64::from(rect.width().min(rect.height())).max(1.0);
    View {
        rect,
        centre: [0.0, 0.0],
        points_per_metre: size / (2.0 * extent.max(1e-6)),
    }
}

/// The structure of `design` (its `mech`) in configuration `q` as a scene:
/// ring, actuator, struts, wings, hinges, coloured by bending stress, or all
/// in `tint` where one is given (the rest shape's ghost, a reference). Where the parts are comes
/// from [`crate::prb::pose`]; this only chooses widths and colours.
pub fn structure(
    design: &Design,
    mech: &Mechanism,
    q: &DVector<f64>,
    palette: &Palette,
    tint: Option<egui::Color32>,
    scene: &mut Scene,
) {
    let tint = |c| tint.unwrap_or(c);
    let pose = crate::prb::pose(mech, q);
    // Ring: the n = 2 ellipse of the actuator's stroke, moved with R1 and R2.
    let r = design.ring.radius;
    let ratio = mech
        .ring
        .as_ref()
        .map_or(0.0, |ring| ring.stress(pose.stroke) / ring.allowed_stress);
    let ring_color = tint(stress_color(ratio));
    let n = 72;
    let point = |i: usize| {
        let th = 2.0 * PI * i as f64 / n as f64;
        let rr = r - 0.5 * pose.stroke * (2.0 * th).cos();
        let (x, y) = (rr * th.cos(), rr * th.sin());
        let (s, c) = pose.ring_rotation.sin_cos();
        let o = pose.ring_centre;
        [o[0] + c * x - s * y, o[1] + s * x + c * y]
    };
    for i in 0..n {
        scene.segments.push(Segment {
            a: point(i),
            b: point(i + 1),
            width: theme::RING_WIDTH,
            color: ring_color,
        });
    }
    if let Some([pa, pb]) = pose.actuator {
        scene.segments.push(Segment {
            a: pa,
            b: pb,
            width: 8.0,
            color: tint(palette.actuator),
        });
    }
    for member in &pose.members {
        let (width, color) = match member.role {
            BodyRole::Strut { .. } => (theme::STRUT_WIDTH, palette.strut),
            _ => (theme::WING_WIDTH, palette.wing),
        };
        scene.segments.push(Segment {
            a: member.ends[0],
            b: member.ends[1],
            width,
            color: tint(color),
        });
    }
    // The test rig's springs: from their ring points, radially out to a
    // ground bar that stays put.
    for bushing in mech.bushings.iter().filter(|b| b.body_b.is_none()) {
        let from = crate::prb::world_point(mech, q, bushing.body_a, bushing.point);
        rig_spring(from, bushing.point, r, tint(palette.strut), scene);
    }
    // Flexure hinges, coloured by surface stress over the allowed stress.
    for flexure in &pose.flexures {
        let ratio = flexure.stress / flexure.rating.allowed_stress;
        if flexure.ends[0] != flexure.ends[1] {
            scene.segments.push(Segment {
                a: flexure.ends[0],
                b: flexure.ends[1],
                width: theme::STRUT_WIDTH,
                color: tint(stress_color(ratio)),
            });
        }
        scene.discs.push(Disc {
            centre: flexure.point,
            radius: theme::HINGE_RADIUS,
            color: tint(stress_color(ratio)),
        });
    }
}

/// A rig spring drawn from `from` (where its ring point is now, m) to its
/// ground, 0.4 ring radii `radius` (m) radially out from `rest` (the point
/// at rest): a zigzag of eight legs and a bar across at the ground.
fn rig_spring(
    from: [f64; 2],
    rest: [f64; 2],
    radius: f64,
    color: egui::Color32,
    scene: &mut Scene,
) {
    let length = rest[0].hypot(rest[1]).max(1e-9);
    let out = [rest[0] / length, rest[1] / length];
    let ground = [
        rest[0] + 0.4 * radius * out[0],
        rest[1] + 0.4 * radius * out[1],
    ];
    let across = [-out[1], out[0]];
    let legs = 8;
    let zig = 0.06 * radius;
    let at = |k: usize| {
        let t = k as f64 / legs as f64;
        let side = match k {
            0 => 0.0,
            k if k == legs => 0.0,
            k if k % 2 == 1 => zig,
            _ => -zig,
        };
        [
            from[0] + t * (ground[0] - from[0]) + side * across[0],
            from[1] + t * (ground[1] - from[1]) + side * across[1],
        ]
    };
    for k in 0..legs {
        scene.segments.push(Segment {
            a: at(k),
            b: at(k + 1),
            width: theme::STRUT_WIDTH,
            color,
        });
    }
    let bar = 0.15 * radius;
    scene.segments.push(Segment {
        a: [ground[0] - bar * across[0], ground[1] - bar * across[1]],
        b: [ground[0] + bar * across[0], ground[1] + bar * across[1]],
        width: theme::WING_WIDTH,
        color,
    });
}

/// The scale bar at the canvas's lower left: the round length (1, 2 or 5
/// times a power of ten, m) that spans 40 to 100 points at the view's
/// scale, so that it follows a zoom.
pub fn scale_bar(painter: &egui::Painter, view: &View, palette: &Palette) -> Rect {
    let metres = bar_length(view.points_per_metre);
    let length = (metres * view.points_per_metre) as f32;
    let a = view.rect.left_bottom() + egui::vec2(16.0, -16.0);
    let b = a + egui::vec2(length, 0.0);
    let stroke = Stroke::new(2.0, palette.ink);
    painter.line_segment([a, b], stroke);
    painter.line_segment([a, a - egui::vec2(0.0, 5.0)], stroke);
    painter.line_segment([b, b - egui::vec2(0.0, 5.0)], stroke);
    let label = if metres >= 1e-3 {
        format!("{:.0} mm", metres * 1e3)
    } else {
        format!("{:.0} µm", metres * 1e6)
    };
    let text = painter.text(
        a + egui::vec2(0.5 * length, -8.0),
        Align2::CENTER_BOTTOM,
        label,
        FontId::proportional(12.0),
        palette.ink,
    );
    Rect::from_two_pos(a, b).union(text)
}

/// The round length (m) whose bar spans 40 to 100 points at
/// `points_per_metre`.
pub fn bar_length(points_per_metre: f64) -> f64 {
    let at_least = 40.0 / points_per_metre.max(f64::MIN_POSITIVE);
    let decade = 10f64.powf(at_least.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * decade)
        .find(|&l| l >= at_least * (1.0 - 1e-9))
        .unwrap_or(10.0 * decade)
}

/// The legend of the stress colours, right of `beside` (the scale bar): a
/// bar from unstressed to the allowed stress, as a fraction of it.
pub fn stress_legend(painter: &egui::Painter, beside: Rect, palette: &Palette) {
    let width = 100.0;
    let left = egui::pos2(beside.right() + 24.0, beside.bottom() - 8.0);
    let steps = 20;
    for k in 0..steps {
        let x0 = left.x + width * k as f32 / steps as f32;
        let x1 = left.x + width * (k + 1) as f32 / steps as f32;
        let ratio = (f64::from(k) + 0.5) / f64::from(steps);
        painter.rect_filled(
            Rect::from_min_max(egui::pos2(x0, left.y - 6.0), egui::pos2(x1, left.y)),
            0.0,
            stress_color(ratio),
        );
    }
    let font = FontId::proportional(12.0);
    painter.text(
        left + egui::vec2(0.0, -9.0),
        Align2::LEFT_BOTTOM,
        "0",
        font.clone(),
        palette.ink,
    );
    painter.text(
        left + egui::vec2(width, -9.0),
        Align2::RIGHT_BOTTOM,
        "allowed",
        font.clone(),
        palette.ink,
    );
    painter.text(
        left + egui::vec2(0.5 * width, -22.0),
        Align2::CENTER_BOTTOM,
        "bending stress",
        font,
        palette.ink,
    );
}

/// The value a handle shows while dragged, in display units.
pub fn handle_value(design: &Design, handle: Handle) -> String {
    match handle {
        Handle::RingRadius => format!("R = {:.2} mm", 1e3 * design.ring.radius),
        Handle::StripThickness => format!("t = {:.1} µm", 1e6 * design.ring.thickness),
        Handle::WingRoot(i) => design.wings.get(i).map_or(String::new(), |w| {
            format!("wing {i} hinge at {:.1}°", w.ring_angle.to_degrees())
        }),
        Handle::StrutRing(i, end) => match end_of(design, i, end) {
            Some(StrutEnd::Ring { angle }) => {
                format!("strut {i} on ring at {:.1}°", angle.to_degrees())
            }
            _ => String::new(),
        },
        Handle::StrutWing(i, end) => match end_of(design, i, end) {
            Some(StrutEnd::Wing { position, .. }) => {
                format!("strut {i} on wing at {:.3} mm", 1e3 * position)
            }
            _ => String::new(),
        },
    }
}

/// The interactive area of a handle at screen point `p` reaching `reach`
/// points each way.
pub fn handle_rect(p: Pos2, reach: f32) -> Rect {
    Rect::from_center_size(p, egui::vec2(2.0, 2.0) * reach)
}

/// What a handle senses: drags, and clicks, which give it keyboard focus
/// (then the arrow keys nudge it by [`NUDGE`]).
pub fn handle_sense() -> Sense {
    Sense::click_and_drag()
}

/// How far one arrow-key press moves a focused handle, m.
pub const NUDGE: f64 = 0.25e-3;

/// Where a check that warns or fails marks its part on the canvas: the
/// flexures and strut ends it names (a circle at the pivot), the wings and
/// struts (their members), or the ring (its outline); world points, m.
#[derive(Debug, Clone, PartialEq)]
pub enum CheckMark {
    /// A circle about this point.
    Point([f64; 2]),
    /// A member drawn over.
    Member([[f64; 2]; 2]),
    /// The ring's outline: its centre and radius.
    Ring([f64; 2], f64),
}

/// The marks of every check of `checks` that is not a pass, with its
/// verdict, for `design`'s mechanism `mech` in configuration `q`.
pub fn check_marks(
    design: &Design,
    mech: &Mechanism,
    q: &DVector<f64>,
    checks: &crate::analysis::DesignChecks,
) -> Vec<(crate::analysis::Verdict, CheckMark)> {
    use crate::analysis::{Part, Verdict};
    use crate::design::StrutEnd;
    let pose = crate::prb::pose(mech, q);
    let flexure = |name: &str| {
        pose.flexures
            .iter()
            .find(|f| f.name == name)
            .map(|f| CheckMark::Point(f.point))
    };
    let members = |want: &dyn Fn(BodyRole) -> bool| -> Vec<CheckMark> {
        pose.members
            .iter()
            .filter(|m| want(m.role))
            .map(|m| CheckMark::Member(m.ends))
            .collect()
    };
    let wing = |w: usize| members(&|r| r.wing() == Some(w));
    let strut = |s: usize| members(&|r| r.strut() == Some(s));
    let mut marks = Vec::new();
    for check in checks.checks.iter().filter(|c| c.verdict != Verdict::Pass) {
        let found: Vec<CheckMark> = match &check.part {
            Part::Vehicle => Vec::new(),
            Part::Ring => vec![CheckMark::Ring(pose.ring_centre, design.ring.radius)],
            Part::Flexure { name } => flexure(name).into_iter().collect(),
            Part::StrutEnd { strut, wing } => design
                .struts
                .get(*strut)
                .into_iter()
                .flat_map(|m| [("from", &m.from), ("to", &m.to)])
                .filter(|(_, end)| matches!(end, StrutEnd::Wing { wing: w, .. } if w == wing))
                .filter_map(|(end, _)| flexure(&crate::mechanism::strut_flexure_name(*strut, end)))
                .collect(),
            Part::Wings { wings: [a, b] } => wing(*a).into_iter().chain(wing(*b)).collect(),
            Part::WingAndStrut { wing: w, strut: s } => {
                wing(*w).into_iter().chain(strut(*s)).collect()
            }
        };
        marks.extend(found.into_iter().map(|m| (check.verdict, m)));
    }
    marks
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bar's length is round and spans 40 to 100 points at any zoom.
    #[test]
    fn the_scale_bar_follows_the_zoom() {
        assert!((bar_length(4700.0) - 0.01).abs() < 1e-15);
        for zoom in [0.25, 1.0, 3.0, 37.0, 400.0] {
            let ppm = 4700.0 * zoom;
            let l = bar_length(ppm);
            let points = l * ppm;
            assert!((40.0 - 1e-9..=100.0).contains(&points), "{zoom}: {points}");
            let mantissa = l / 10f64.powf(l.log10().floor());
            assert!(
                [1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-9),
                "{l}"
            );
        }
    }
}

/// A part of the structure the pointer can be over, by its index in a
/// [`crate::prb::Pose`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PartAt {
    /// A flexure hinge, by its index in the pose's flexures.
    Flexure(usize),
    /// A wing segment or a strut, by its index in the pose's members.
    Member(usize),
    /// The ring.
    Ring,
}

/// The part of `pose` nearest `point` (m) within `tolerance` (m): a flexure
/// first (short, at the attachment points), then a wing or a strut, then
/// the ring (of `radius`, m, about the pose's ring centre).
pub fn part_at(
    pose: &crate::prb::Pose,
    radius: Option<f64>,
    point: [f64; 2],
    tolerance: f64,
) -> Option<PartAt> {
    let near = |ends: [[f64; 2]; 2]| segment_distance(ends, [point, point]);
    let nearest = |distances: &mut dyn Iterator<Item = (usize, f64)>| {
        distances
            .filter(|(_, d)| *d <= tolerance)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    };
    let flexure = nearest(&mut pose.flexures.iter().map(|f| near(f.ends)).enumerate());
    let member = || nearest(&mut pose.members.iter().map(|m| near(m.ends)).enumerate());
    let on_ring = || {
        radius.is_some_and(|r| {
            let c = pose.ring_centre;
            ((point[0] - c[0]).hypot(point[1] - c[1]) - r).abs() <= tolerance
        })
    };
    flexure
        .map(PartAt::Flexure)
        .or_else(|| member().map(PartAt::Member))
        .or_else(|| on_ring().then_some(PartAt::Ring))
}

/// The instant an inspection reads: a configuration, its pose, and the
/// gain that scales what is evaluated there to the motion shown (1 for a
/// state of the nonlinear start-up; for the linear forced response the
/// configuration is a small multiple of it, since a large rotation
/// superposed linearly would stretch the flexures).
#[derive(Debug, Clone, Copy)]
pub struct Instant<'a> {
    /// The configuration (x, y, φ per body; m, rad).
    pub q: &'a DVector<f64>,
    /// Its pose.
    pub pose: &'a crate::prb::Pose<'a>,
    /// The gain to the motion shown.
    pub gain: f64,
}

/// What the inspection of `part` says: what it is and, at the instant
/// shown (`now`; none for a mode, whose amplitude is arbitrary) and over
/// the steady `cycle` at the drive frequency, its bending stress against
/// the allowed stress (flexures, the ring), a strut's axial force, a
/// wing's rotation. `drawn` is the pose the part was found in.
pub fn inspection_text(
    mech: &Mechanism,
    part: PartAt,
    drawn: &crate::prb::Pose,
    now: Option<Instant>,
    cycle: Option<&crate::analysis::SteadyCycle>,
) -> String {
    let mpa = |pa: f64| format!("{:.0} MPa", pa / 1e6);
    let mn = |n: f64| format!("{:.1} mN", n * 1e3);
    let over_cycle = |value: Option<String>| {
        value.map_or_else(
            || "no steady cycle (undamped at resonance)".to_owned(),
            |v| format!("{v} peak over the steady cycle"),
        )
    };
    match part {
        PartAt::Flexure(i) => {
            let Some(f) = drawn.flexures.get(i) else {
                return String::new();
            };
            let mut text = format!(
                "{} (flexure)\nbending stress: {}{}; allowed {}",
                f.name,
                now.and_then(|n| n.pose.flexures.get(i).map(|g| n.gain * g.stress))
                    .map_or_else(String::new, |g| format!("{} now, ", mpa(g))),
                over_cycle(cycle.and_then(|c| c.flexure_stress.get(i)).map(|&s| mpa(s))),
                mpa(f.rating.allowed_stress)
            );
            if let Some(&peak) = cycle.and_then(|c| c.flexure_force.get(i))
                && peak > 0.0
            {
                text += &format!("\naxial force: {} peak", mn(peak));
            }
            text
        }
        PartAt::Member(m) => {
            let Some(member) = drawn.members.get(m) else {
                return String::new();
            };
            if let Some(w) = member.role.wing() {
                let b = member.body;
                let turned = now
                    .and_then(|n| n.q.get(3 * b + 2).map(|r| n.gain * r))
                    .map_or_else(String::new, |r| format!("{:.1}° now, ", r.to_degrees()));
                format!(
                    "wing {w}\nrotation: {turned}root {}",
                    over_cycle(
                        cycle
                            .and_then(|c| c.wing_rotation.get(w))
                            .map(|r| format!("±{:.1}°", r.to_degrees()))
                    )
                )
            } else if let Some(s) = member.role.strut() {
                let prefix = format!("strut {s} ");
                let ends: Vec<usize> = drawn
                    .flexures
                    .iter()
                    .enumerate()
                    .filter(|(_, f)| f.name.starts_with(&prefix))
                    .map(|(i, _)| i)
                    .collect();
                let peak = cycle.map(|c| {
                    ends.iter()
                        .filter_map(|&i| c.flexure_force.get(i))
                        .fold(0.0, |a: f64, &b| a.max(b))
                });
                if peak == Some(0.0) {
                    return format!(
                        "strut {s}\naxial force: carried by pin joints, whose force the \
                         paper's model does not report"
                    );
                }
                let force_now = now.map(|n| {
                    n.gain
                        * ends
                            .iter()
                            .filter_map(|&i| n.pose.flexures.get(i))
                            .map(|f| f.axial_force)
                            .fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a })
                });
                format!(
                    "strut {s}\naxial force: {}{}",
                    force_now.map_or_else(String::new, |f| format!(
                        "{} now ({}), ",
                        mn(f.abs()),
                        if f < 0.0 { "compression" } else { "tension" }
                    )),
                    over_cycle(peak.map(mn))
                )
            } else {
                String::new()
            }
        }
        PartAt::Ring => {
            let allowed = mech.ring.as_ref().map_or(0.0, |r| r.allowed_stress);
            let stress_now = now
                .and_then(|n| {
                    crate::analysis::ring_bending_stress(mech, n.q, n.pose).map(|s| n.gain * s)
                })
                .map_or_else(String::new, |s| format!("{} now, ", mpa(s)));
            format!(
                "ring\nbending stress: {stress_now}{}; allowed {}",
                over_cycle(cycle.map(|c| mpa(c.ring_stress))),
                mpa(allowed)
            )
        }
    }
}
