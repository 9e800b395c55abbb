//! Mirror symmetry of a mechanism, for integrating a symmetric motion on
//! one of each set of mirror images (docs/model.md §5).
//!
//! A mechanism that is its own image in the ring's vertical axis (x ↦ −x),
//! its horizontal axis (y ↦ −y) or both, its actuator included (the paper's
//! drive across the vertical diameter), keeps that symmetry in a start-up
//! from rest: every
//! body moves as the mirror image of its partner, and a body on an axis
//! moves along it without turning. The motion is then that of one
//! representative of each set of mirror images (its orbit), and its
//! equations are those of the whole mechanism projected onto the symmetric
//! displacements q = q₀ + T z: Tᵀ M T z̈ = Tᵀ Q(q₀ + T z). Since a mirror
//! image's forces are the mirror image of its partner's, Tᵀ Q sums only one
//! element of each orbit, weighted by the orbit's size
//! ([`System::representatives`]).
//!
//! Symmetry is established, never assumed: bodies are paired by their
//! centres and masses, elements by the bodies they join, and every pairing
//! is then checked on the equations themselves, at a displacement and a
//! velocity of no symmetry: each element's forces at the mirrored state
//! must be the mirror image of its partner's, and so must the mass matrix's
//! product and the whole system's forces.

use nalgebra::{DMatrix, DVector};

use super::system::{Element, System};

/// The sign each of a body's displacements (x, y, φ) takes in a mirror
/// image: in the vertical axis (x ↦ −x, a turn reversed), in the horizontal
/// axis (y ↦ −y, a turn reversed).
const MIRROR_SIGNS: [[f64; 3]; 2] = [[-1.0, 1.0, -1.0], [1.0, -1.0, -1.0]];

/// Relative tolerance of the pairings: positions as a share of the
/// mechanism's size, masses, and forces as a share of the largest.
const TOLERANCE: f64 = 1e-9;

/// A mirror image of a system's coordinates: the body each body maps to,
/// and the signs of its (x, y, φ).
#[derive(Debug, Clone)]
struct Image {
    bodies: Vec<usize>,
    signs: [f64; 3],
}

impl Image {
    fn identity(bodies: usize) -> Image {
        Image {
            bodies: (0..bodies).collect(),
            signs: [1.0; 3],
        }
    }

    /// This image after `other`.
    fn after(&self, other: &Image) -> Image {
        Image {
            bodies: other.bodies.iter().map(|&b| self.bodies[b]).collect(),
            signs: std::array::from_fn(|c| self.signs[c] * other.signs[c]),
        }
    }

    /// The image P u of a displacement (or velocity, or force) `u`.
    fn apply(&self, u: &DVector<f64>) -> DVector<f64> {
        let mut out = DVector::zeros(u.len());
        for (b, &image) in self.bodies.iter().enumerate() {
            for c in 0..3 {
                out[3 * image + c] = self.signs[c] * u[3 * b + c];
            }
        }
        out
    }

    fn body(&self, body: Option<usize>) -> Option<usize> {
        body.map(|b| self.bodies[b])
    }
}

/// A mirror-symmetric system reduced to one representative of each orbit.
pub(crate) struct Mirror {
    /// The representatives of the element orbits, each weighted by its
    /// orbit's size.
    pub system: System,
    /// Per coordinate of the whole system: the reduced coordinate it
    /// follows and its sign, or `None` where the symmetry holds it at rest
    /// (a body on an axis moving across it or turning).
    pub coordinates: Vec<Option<(usize, f64)>>,
    /// Per reduced coordinate: the coordinate of the whole system it is.
    pub sources: Vec<usize>,
    /// The coordinates the representatives' forces act on that follow a
    /// reduced coordinate: (coordinate, reduced coordinate, sign). Their
    /// tangent is zero elsewhere.
    touched: Vec<(usize, usize, f64)>,
    /// Tᵀ M T (kg, kg m, kg m²).
    pub mass: DMatrix<f64>,
}

impl Mirror {
    /// The reduction of `system` by the mirror images it is its own image
    /// in, or `None` where it has none (or joints, whose constraints are not
    /// reduced).
    pub(crate) fn find(system: &System) -> Option<Mirror> {
        if system.constraints() > 0 {
            return None;
        }
        let n = system.coordinates();
        let bodies = n / 3;
        let elements = system.elements();
        // Each mirror the system is its own image in, with each element's
        // partner there.
        let probe = Probe::new(system, &elements);
        let (images, partners): (Vec<Image>, Vec<Vec<usize>>) = MIRROR_SIGNS
            .iter()
            .filter_map(|&signs| mirror_image(system, &elements, &probe, signs))
            .unzip();
        if let [a, b] = images.as_slice() {
            // Two mirrors that pair bodies each their own way do not make
            // one symmetry.
            if a.after(b).bodies != b.after(a).bodies {
                return None;
            }
        }
        let mut group = vec![Image::identity(bodies)];
        for image in &images {
            let composed: Vec<Image> = group.iter().map(|g| image.after(g)).collect();
            group.extend(composed);
        }
        if group.len() == 1 {
            return None;
        }
        // Body orbits: each body's representative is the lowest index among
        // its images, and the representative's displacements are free where
        // every image that leaves it in place keeps their sign.
        let representative: Vec<usize> = (0..bodies)
            .map(|b| group.iter().map(|g| g.bodies[b]).min().unwrap_or(b))
            .collect();
        let mut coordinates = vec![None; n];
        let mut sources = Vec::new();
        for b in (0..bodies).filter(|&b| representative[b] == b) {
            for c in 0..3 {
                let free = group
                    .iter()
                    .filter(|g| g.bodies[b] == b)
                    .all(|g| g.signs[c] > 0.0);
                if free {
                    coordinates[3 * b + c] = Some((sources.len(), 1.0));
                    sources.push(3 * b + c);
                }
            }
        }
        for (b, &rep) in representative
            .iter()
            .enumerate()
            .filter(|(b, rep)| b != *rep)
        {
            // The image g that carries b's representative to b.
            let g = group.iter().find(|g| g.bodies[rep] == b)?;
            for c in 0..3 {
                coordinates[3 * b + c] =
                    coordinates[3 * rep + c].map(|(j, _): (usize, f64)| (j, g.signs[c]));
            }
        }
        // Element orbits, each represented by its lowest index.
        let mut weighted = Vec::new();
        for (i, &element) in elements.iter().enumerate() {
            let mut orbit = vec![i];
            let mut k = 0;
            while k < orbit.len() {
                for partner in &partners {
                    let image = partner[orbit[k]];
                    if !orbit.contains(&image) {
                        orbit.push(image);
                    }
                }
                k += 1;
            }
            if orbit.iter().min() == Some(&i) {
                weighted.push((element, orbit.len() as f64));
            }
        }
        let every: Vec<(usize, usize, f64)> = coordinates
            .iter()
            .enumerate()
            .filter_map(|(a, c)| c.map(|(j, sign)| (a, j, sign)))
            .collect();
        let mut mass = DMatrix::zeros(sources.len(), sources.len());
        add_congruence(&every, &probe.mass, 1.0, &mut mass);
        let mut acted_on = vec![false; bodies];
        for (element, _) in &weighted {
            for body in system.element_bodies(*element).into_iter().flatten() {
                acted_on[body] = true;
            }
        }
        let touched = every
            .into_iter()
            .filter(|&(a, _, _)| acted_on[a / 3])
            .collect();
        let mirror = Mirror {
            system: system.representatives(&weighted),
            coordinates,
            sources,
            touched,
            mass,
        };
        mirror.acts_as(system, &probe).then_some(mirror)
    }

    /// Whether the weighted representatives act on a symmetric state as
    /// the whole system does (Tᵀ Q alike): every kind of element carried
    /// over, every weight right.
    fn acts_as(&self, whole: &System, probe: &Probe) -> bool {
        let n = whole.coordinates();
        let project = |f: &DVector<f64>| {
            let mut reduced = vec![0.0; self.size()];
            self.reduce(f.as_slice(), &mut reduced);
            let mut out = DVector::zeros(n);
            self.expand(&reduced, out.as_mut_slice());
            out
        };
        let (u, v) = (project(&probe.u), project(&probe.v));
        let q = whole.rest() + &u;
        let (t, drive_hz) = PROBE_AT;
        let mut forces = DVector::zeros(n);
        let mut represented = DVector::zeros(n);
        whole.forces(&q, &v, t, drive_hz, &mut forces);
        self.system.forces(&q, &v, t, drive_hz, &mut represented);
        close(&project(&forces), &project(&represented), probe.size)
    }

    /// Number of reduced coordinates.
    pub(crate) fn size(&self) -> usize {
        self.sources.len()
    }

    /// Tᵀ `full`: a force on the whole system's coordinates as one on the
    /// reduced, into `out`.
    pub(crate) fn reduce(&self, full: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        for (f, c) in full.iter().zip(&self.coordinates) {
            if let Some((j, sign)) = c {
                out[*j] += sign * f;
            }
        }
    }

    /// T `reduced`: a reduced displacement as the whole system's, into `out`.
    pub(crate) fn expand(&self, reduced: &[f64], out: &mut [f64]) {
        for (o, c) in out.iter_mut().zip(&self.coordinates) {
            *o = c.map_or(0.0, |(j, sign)| sign * reduced[j]);
        }
    }

    /// Tᵀ `full` T of a square matrix on the whole system's coordinates
    /// that is zero but on the coordinates the representatives act on (their
    /// tangent stiffness or damping), added into `out` times `scale`.
    pub(crate) fn add_reduced(&self, full: &DMatrix<f64>, scale: f64, out: &mut DMatrix<f64>) {
        add_congruence(&self.touched, full, scale, out);
    }
}

/// Adds `scale` Tᵀ `full` T into `out`, T given by its entries (whole
/// coordinate, reduced coordinate, sign), where `full` is zero outside
/// their whole coordinates.
fn add_congruence(
    entries: &[(usize, usize, f64)],
    full: &DMatrix<f64>,
    scale: f64,
    out: &mut DMatrix<f64>,
) {
    for &(b, j, sj) in entries {
        let column = full.column(b);
        for &(a, i, si) in entries {
            out[(i, j)] += scale * si * sj * column[a];
        }
    }
}

/// The state the pairings are checked at, with what the system does there.
struct Probe {
    mass: DMatrix<f64>,
    /// A displacement and a velocity of no symmetry (m, rad; m/s, rad/s).
    u: DVector<f64>,
    v: DVector<f64>,
    /// The whole system's forces at q₀ + u, v, and each element's.
    forces: DVector<f64>,
    element_forces: Vec<DVector<f64>>,
    /// The mechanism's size, m: its farthest rest centre from the origin
    /// on either axis.
    size: f64,
}

/// The instant and drive frequency of the checks' states: a drive force
/// neither zero nor at its peak.
const PROBE_AT: (f64, f64) = (0.2, 1.0);

impl Probe {
    fn new(system: &System, elements: &[Element]) -> Probe {
        let n = system.coordinates();
        // Of the size of a start-up's motion.
        let wave = |i: usize, k: f64| (k * (i as f64 + 1.0)).sin();
        let size = |i: usize, turn: f64, shift: f64| if i % 3 == 2 { turn } else { shift };
        let u = DVector::from_fn(n, |i, _| size(i, 0.05, 1e-4) * wave(i, 0.77));
        let v = DVector::from_fn(n, |i, _| size(i, 5.0, 0.01) * wave(i, 1.31));
        let q = system.rest() + &u;
        let (forces, element_forces) = evaluate(system, elements, &q, &v);
        Probe {
            mass: system.mass_matrix(),
            size: system.rest().amax().max(f64::MIN_POSITIVE),
            u,
            v,
            forces,
            element_forces,
        }
    }
}

/// The whole system's forces at (q, q̇) and each element's (N, N m).
fn evaluate(
    system: &System,
    elements: &[Element],
    q: &DVector<f64>,
    v: &DVector<f64>,
) -> (DVector<f64>, Vec<DVector<f64>>) {
    let n = system.coordinates();
    let (t, drive_hz) = PROBE_AT;
    let mut forces = DVector::zeros(n);
    system.forces(q, v, t, drive_hz, &mut forces);
    let each = elements
        .iter()
        .map(|&element| {
            let mut f = DVector::zeros(n);
            system.element_forces(element, q, v, PROBE_AT, &mut f);
            f
        })
        .collect();
    (forces, each)
}

/// Whether `a` and `b` (per body: two forces and a moment, or two
/// translations' and a turn's worth) agree to [`TOLERANCE`] of the larger
/// entry of each kind: forces of the largest force, moments of the largest
/// moment or the largest force on the mechanism's `size` (m), whichever is
/// larger (a moment that cancels to nearly nothing keeps the round-off of
/// its terms); not where an entry is not a number.
fn close(a: &DVector<f64>, b: &DVector<f64>, size: f64) -> bool {
    let kind = |i: usize| usize::from(i % 3 == 2);
    let mut scale = [0.0_f64; 2];
    for (i, (x, y)) in a.iter().zip(b.iter()).enumerate() {
        scale[kind(i)] = scale[kind(i)].max(x.abs()).max(y.abs());
    }
    scale[1] = scale[1].max(scale[0] * size);
    a.iter()
        .zip(b.iter())
        .enumerate()
        .all(|(i, (x, y))| (x - y).abs() <= TOLERANCE * scale[kind(i)])
}

/// The mirror image with `signs` of `system`, where the system is its own
/// image there, with each element's partner in it: each body paired with
/// the one at its mirrored centre with its masses, each element with the
/// one of its kind on the mirrored bodies that acts with the mirror image
/// of its forces, and the mass matrix and the whole system's forces
/// mirrored, all at the `probe`'s state of no symmetry.
fn mirror_image(
    system: &System,
    elements: &[Element],
    probe: &Probe,
    signs: [f64; 3],
) -> Option<(Image, Vec<usize>)> {
    let n = system.coordinates();
    let bodies = n / 3;
    let rest = system.rest().as_slice();
    let mass = &probe.mass;
    let diagonal = mass.diagonal();
    let size = probe.size;
    let same = |a: f64, b: f64, scale: f64| (a - b).abs() <= TOLERANCE * scale;
    let centres: Vec<&[f64]> = rest.chunks_exact(3).collect();
    let masses: Vec<&[f64]> = diagonal.as_slice().chunks_exact(3).collect();
    let mut images = Vec::with_capacity(bodies);
    for (centre, masses_b) in centres.iter().zip(&masses) {
        let image = [signs[0] * centre[0], signs[1] * centre[1]];
        let mut matches = centres
            .iter()
            .zip(&masses)
            .enumerate()
            .filter(|(_, (c, m))| {
                same(c[0], image[0], size)
                    && same(c[1], image[1], size)
                    && m.iter()
                        .zip(masses_b.iter())
                        .all(|(&m, &mb)| same(m, mb, m.abs().max(mb.abs())))
            });
        match (matches.next(), matches.next()) {
            (Some((p, _)), None) => images.push(p),
            _ => return None,
        }
    }
    if (0..bodies).any(|b| images[images[b]] != b) {
        return None;
    }
    let image = Image {
        bodies: images,
        signs,
    };
    if !close(
        &(mass * image.apply(&probe.u)),
        &image.apply(&(mass * &probe.u)),
        size,
    ) {
        return None;
    }
    let q_image = system.rest() + image.apply(&probe.u);
    let (forces, element_forces) = evaluate(system, elements, &q_image, &image.apply(&probe.v));
    if !close(&forces, &image.apply(&probe.forces), size) {
        return None;
    }
    // Each element's partner, the only one it may have.
    let kind = |e: &Element| std::mem::discriminant(e);
    let mut partners = Vec::with_capacity(elements.len());
    let mut taken = vec![false; elements.len()];
    for (element, own) in elements.iter().zip(&probe.element_forces) {
        let [a, b] = system.element_bodies(*element);
        let mirrored = [image.body(a), image.body(b)];
        let own = image.apply(own);
        let partner = elements
            .iter()
            .zip(&element_forces)
            .position(|(candidate, f)| {
                let bodies = system.element_bodies(*candidate);
                kind(candidate) == kind(element)
                    && (bodies == mirrored || bodies == [mirrored[1], mirrored[0]])
                    && close(f, &own, size)
            })?;
        if std::mem::replace(&mut taken[partner], true) {
            return None;
        }
        partners.push(partner);
    }
    Some((image, partners))
}

#[cfg(test)]
#[allow(clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;
    use crate::analysis::prb_mechanism;
    use crate::design::preset;

    /// The last check of [`Mirror::find`] catches representatives that do
    /// not stand for the whole system: Design 3's found reduction acts as
    /// the whole system, and so does every element of it at weight 1 (the
    /// whole system itself); the same coordinates with no elements, or with
    /// every element counted twice, do not.
    #[test]
    fn representatives_that_do_not_stand_for_the_whole_system_are_refused() {
        let mech = prb_mechanism(&preset("design3").expect("a preset")).expect("a mechanism");
        let system = System::new(&mech);
        let elements = system.elements();
        let probe = Probe::new(&system, &elements);
        let found = Mirror::find(&system).expect("Design 3 is symmetric");
        assert!(found.acts_as(&system, &probe));
        let each = |weight: f64| -> Vec<(Element, f64)> {
            elements.iter().map(|&e| (e, weight)).collect()
        };
        let whole = Mirror {
            system: system.representatives(&each(1.0)),
            coordinates: found.coordinates.clone(),
            sources: found.sources.clone(),
            touched: found.touched.clone(),
            mass: found.mass.clone(),
        };
        assert!(whole.acts_as(&system, &probe));
        for weighted in [Vec::new(), each(2.0)] {
            let wrong = Mirror {
                system: system.representatives(&weighted),
                coordinates: found.coordinates.clone(),
                sources: found.sources.clone(),
                touched: found.touched.clone(),
                mass: found.mass.clone(),
            };
            assert!(
                !wrong.acts_as(&system, &probe),
                "{} elements",
                weighted.len()
            );
        }
    }
}
