//! Inner-loop benchmarks: BVH traversal (closest hit and shadow any-hit) in rays per
//! second, and the shading of one sample, so that a regression is seen in isolation.
//! Run with `cargo bench --bench trace`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use povrs::accel::Aggregate;
use povrs::render::trace::Tracer;
use povrs::scene::Scene;
use povrs::scene::geometry::Ray;
use povrs::{RenderOptions, procedural};

fn load(text: &str) -> Scene {
    povrs::load_source("bench.pov", text, &RenderOptions::default())
        .expect("generated scene parses")
        .scene
}

/// Camera rays of a `w × h` image, row-major.
fn camera_rays(scene: &Scene, w: u32, h: u32) -> Vec<Ray> {
    (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter_map(|(x, y)| scene.camera.ray(x as f64, y as f64, w as f64, h as f64))
        .collect()
}

fn traversal(c: &mut Criterion) {
    let mut g = c.benchmark_group("traversal");
    g.sample_size(20).measurement_time(Duration::from_secs(6));
    for (name, scene) in [
        (
            "mesh 1M closest",
            load(&procedural::displaced_sphere_scene(1_000_000)),
        ),
        (
            "spheres 1000 closest",
            load(&procedural::sphere_field_scene(1000)),
        ),
    ] {
        let agg = Aggregate::build(&scene.objects);
        let rays = camera_rays(&scene, 160, 120);
        g.throughput(Throughput::Elements(rays.len() as u64));
        g.bench_function(name, |b| {
            b.iter(|| {
                rays.iter()
                    .filter(|r| {
                        agg.closest(&scene.objects, r, 1e-4, f64::INFINITY, |_| true)
                            .is_some()
                    })
                    .count()
            })
        });
    }
    // Shadow rays towards the first light from the hit points of the camera rays.
    let scene = load(&procedural::sphere_field_scene(1000));
    let agg = Aggregate::build(&scene.objects);
    let light = scene.lights[0].location;
    let shadow: Vec<(Ray, f64)> = camera_rays(&scene, 160, 120)
        .iter()
        .filter_map(|r| {
            agg.closest(&scene.objects, r, 1e-4, f64::INFINITY, |_| true)
                .map(|h| {
                    let p = r.at(h.t);
                    let d = light - p;
                    (Ray::new(p, d.normalize()), d.length())
                })
        })
        .collect();
    g.throughput(Throughput::Elements(shadow.len() as u64));
    g.bench_function("spheres 1000 shadow any-hit", |b| {
        b.iter(|| {
            shadow
                .iter()
                .filter(|(r, d)| agg.any(&scene.objects, r, 1e-3, d - 1e-3, |_| true))
                .count()
        })
    });
    g.finish();
}

fn shading(c: &mut Criterion) {
    let scene = load(&procedural::sphere_field_scene(1000));
    let tracer = Tracer::new(&scene);
    let rays = camera_rays(&scene, 64, 48);
    let mut g = c.benchmark_group("shading");
    g.sample_size(20).measurement_time(Duration::from_secs(5));
    g.throughput(Throughput::Elements(rays.len() as u64));
    g.bench_function("trace + shade one sample (3 lights, shadows)", |b| {
        b.iter(|| {
            rays.iter()
                .map(|r| black_box(tracer.trace_primary(r)).x)
                .sum::<f32>()
        })
    });
    g.finish();
}

criterion_group!(benches, traversal, shading);
criterion_main!(benches);
