//! One-dimensional root finding shared by the solver's searches.

/// Most false positions [`illinois`] takes.
const MAX_ESTIMATES: usize = 200;

/// The zero of `g` between `inner` and `outer`, each (x, g(x)) with
/// g(inner) ≥ 0 > g(outer), by the Illinois variant of regula falsi (a false
/// position that keeps the same end twice halves the other end's value, so
/// both ends close in). Stops where the bracket or two successive estimates
/// lie within `tolerance` (in x) or `g` is 0 at an estimate, after at most
/// 200 estimates; the last estimate (the bracket's middle before the
/// first). Fails where `g` does.
pub fn illinois<E>(
    mut inner: (f64, f64),
    mut outer: (f64, f64),
    tolerance: f64,
    mut g: impl FnMut(f64) -> Result<f64, E>,
) -> Result<f64, E> {
    let mut kept = 0;
    let mut estimate = 0.5 * (inner.0 + outer.0);
    for _ in 0..MAX_ESTIMATES {
        if (outer.0 - inner.0).abs() < tolerance {
            break;
        }
        let next = (inner.0 * outer.1 - outer.0 * inner.1) / (outer.1 - inner.1);
        if !next.is_finite() {
            break;
        }
        let settled = (next - estimate).abs() < tolerance;
        estimate = next;
        let value = g(next)?;
        if value >= 0.0 {
            inner = (next, value);
            if kept == 1 {
                outer.1 *= 0.5;
            }
            kept = 1;
        } else {
            outer = (next, value);
            if kept == -1 {
                inner.1 *= 0.5;
            }
            kept = -1;
        }
        if settled || value == 0.0 {
            return Ok(next);
        }
    }
    Ok(estimate)
}
