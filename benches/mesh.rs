//! Mesh benchmarks: mesh2 parsing throughput, BVH build rate and render time on the
//! procedural displaced sphere at 100k, 1M and 4M triangles, so that the cost growth with
//! size is visible. Run with `cargo bench --bench mesh`.

use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use povrs::procedural::{SCENE_HEADER, displaced_sphere, displaced_sphere_scene};
use povrs::scene::shape::Mesh;
use povrs::scene::{Object, Scene, Shape};
use povrs::{RenderOptions, accel::PartTree};

const SIZES: [usize; 3] = [100_000, 1_000_000, 4_000_000];

/// The benchmark scene with a displaced sphere of about `triangles` triangles, built
/// directly (no text) so that the build and render benchmarks do not pay for parsing.
fn scene(triangles: usize) -> Scene {
    let mut scene = povrs::load_source("bench.pov", SCENE_HEADER, &RenderOptions::default())
        .expect("header parses")
        .scene;
    let (mesh, _) = Mesh::from_mesh2(displaced_sphere(triangles).mesh2_node());
    scene
        .objects
        .push(Object::from_shape(Shape::Mesh(Box::new(mesh))));
    scene
}

fn parse(c: &mut Criterion) {
    // About 11 MB of mesh2 text.
    let text = displaced_sphere_scene(175_000);
    let mut g = c.benchmark_group("parse");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.throughput(Throughput::Bytes(text.len() as u64));
    g.bench_function(format!("mesh2 {:.1} MB", text.len() as f64 / 1e6), |b| {
        b.iter(|| povrs::load_source("bench.pov", &text, &RenderOptions::default()).unwrap())
    });
    g.finish();
}

fn bvh_build(c: &mut Criterion) {
    let mut g = c.benchmark_group("bvh build");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    for n in SIZES {
        let s = scene(n);
        let Some(Shape::Mesh(m)) = s.objects[0].shape() else {
            unreachable!("the bench scene holds one mesh")
        };
        g.throughput(Throughput::Elements(m.triangles.len() as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), m, |b, m| {
            b.iter(|| PartTree::over_mesh(m))
        });
    }
    g.finish();
}

fn render(c: &mut Criterion) {
    let mut g = c.benchmark_group("render 320x240");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let options = RenderOptions {
        width: 320,
        height: 240,
        ..Default::default()
    };
    for n in SIZES {
        let s = scene(n);
        g.throughput(Throughput::Elements(320 * 240));
        g.bench_with_input(BenchmarkId::from_parameter(n), &s, |b, s| {
            b.iter(|| povrs::render::render(s, &options))
        });
    }
    g.finish();
}

criterion_group!(benches, parse, bvh_build, render);
criterion_main!(benches);
