//! Solver benchmarks: assembly, modal analysis and a 300-point frequency
//! response of every preset; the app's whole per-change re-solve; and the
//! 0.5 s start-up transient of Design 3, each of the last two in the
//! default attached-ring PRB model and in the paper's two-halves one; the beam
//! finite-element modal
//! analysis of Design 3 at the default mesh and the beam model's 0.5 s
//! start-up of Design 1; the studies on Design 3: its sensitivity, a
//! 40 × 40 PRB map of its flapping frequency and a 1000-sample tolerance
//! study. Run with `cargo bench`;
//! README records the medians.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use ringwing::analysis::{
    Axis, MapQuantity, StartUp, StudyModel, analyze, default_tolerances, design_map,
    fe_modal_analysis, fe_start_up, resolve, sensitivity, start_up, tolerance_study,
};
use ringwing::design::{Design, PRESET_NAMES, PrbModel, preset};
use ringwing::fe::MeshDensity;

/// The native binary's allocator (`src/main.rs`), so that the studies are
/// measured as the command line and the native app run them (the browser
/// keeps Rust's own).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn resolve_analyses(c: &mut Criterion) {
    for name in PRESET_NAMES {
        let Ok(design) = preset(name) else { continue };
        c.bench_function(&format!("analyze/{name}"), |b| {
            b.iter(|| analyze(black_box(&design)))
        });
    }
}

/// Design 3 in the paper's two-halves PRB model.
fn paper_design3() -> Option<Design> {
    let mut design = preset("design3").ok()?;
    design.options.prb_model = PrbModel::TwoHalves;
    Some(design)
}

/// What the design explorer re-solves on every change (a drag): modes,
/// frequency response, forced response and the transient's initial state;
/// every preset in the default attached-ring model, Design 3 in the
/// paper's two-halves one.
fn per_change(c: &mut Criterion) {
    let designs = PRESET_NAMES
        .iter()
        .filter_map(|name| Some((name.to_string(), preset(name).ok()?)))
        .chain(paper_design3().map(|d| ("design3_paper".to_owned(), d)));
    for (name, design) in designs {
        c.bench_function(&format!("resolve/{name}"), |b| {
            b.iter(|| resolve(black_box(&design)).map(|r| r.analysis.drive_hz))
        });
    }
}

fn transient(c: &mut Criterion) {
    let designs = preset("design3")
        .ok()
        .map(|d| ("design3_0.5s", d))
        .into_iter()
        .chain(paper_design3().map(|d| ("design3_paper_0.5s", d)));
    let mut group = c.benchmark_group("start_up");
    group.sample_size(20);
    for (name, design) in designs {
        group.bench_function(name, |b| b.iter(|| start_up(black_box(&design), 0.5, None)));
    }
    group.finish();
}

/// Meshing, the lowest modes (sparse) and the flapping mode of the beam
/// model: Design 3 at the default mesh, and at a finer one of about 400
/// beams.
fn fe_modal(c: &mut Criterion) {
    let Ok(design) = preset("design3") else {
        return;
    };
    let fine = MeshDensity {
        ring_elements: 192,
        flexure_elements: 8,
        spar_elements: 20,
        strut_elements: 8,
    };
    let mut group = c.benchmark_group("fe_modal");
    group.sample_size(10);
    for (name, density) in [("design3", MeshDensity::default()), ("design3_fine", fine)] {
        group.bench_function(name, |b| {
            b.iter(|| {
                fe_modal_analysis(black_box(&design), density).map(|m| m.flapping_frequency_hz())
            })
        });
    }
    group.finish();
}

/// The beam model's 0.5 s nonlinear start-up as `transient --model fe`
/// runs it: Design 1 (clamped beam wings) at its preset's 92.2 Hz drive, and
/// Design 3 (four hinged wings) at its FE flapping frequency, 22.6 Hz.
fn fe_transient(c: &mut Criterion) {
    let mut group = c.benchmark_group("fe_start_up");
    group.sample_size(10);
    for name in ["design1", "design3"] {
        let Ok(design) = preset(name) else {
            continue;
        };
        let Ok(fe) = fe_modal_analysis(&design, MeshDensity::default()) else {
            continue;
        };
        group.bench_function(format!("{name}_0.5s"), |b| {
            b.iter(|| fe_start_up(black_box(&fe), &design, 0.5, None).map(|s| s.samples().len()))
        });
    }
    group.finish();
}

/// The studies on Design 3: `sensitivity` (two solves of each of its
/// parameters), a 40 × 40 map of the flapping frequency over the ring's
/// and the wing flexures' thickness, and 1000 samples of the default
/// tolerances, the last two in parallel over the cores.
fn studies(c: &mut Criterion) {
    let Ok(design) = preset("design3") else {
        return;
    };
    let mut group = c.benchmark_group("studies");
    group.sample_size(10);
    group.bench_function("sensitivity/design3", |b| {
        b.iter(|| sensitivity(black_box(&design), StudyModel::Prb).map(|s| s.rows.len()))
    });
    let axis = |key: &str, from: f64, to: f64| Axis {
        key: key.to_owned(),
        from,
        to,
        points: 40,
    };
    group.bench_function("map/design3_40x40", |b| {
        b.iter(|| {
            design_map(
                black_box(&design),
                axis("ring.thickness", 1.2e-4, 2.0e-4),
                axis("wing_hinge.thickness", 8e-6, 1.2e-5),
                MapQuantity::FlappingHz,
                StudyModel::Prb,
            )
            .map(|m| m.values.len())
        })
    });
    group.bench_function("tolerance/design3_1000", |b| {
        b.iter(|| {
            tolerance_study(black_box(&design), &default_tolerances(), 1000, 1, &|| {})
                .map(|s| s.samples.len())
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    resolve_analyses,
    per_change,
    transient,
    fe_modal,
    fe_transient,
    studies
);
criterion_main!(benches);
