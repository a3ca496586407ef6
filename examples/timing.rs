use std::time::Instant;
fn main() {
    let p = std::env::args().nth(1).unwrap();
    let t0 = Instant::now();
    let text = std::fs::read_to_string(&p).unwrap();
    let t1 = Instant::now();
    let file = povrs::sdl::SourceFile::new(&p, text);
    let ast = povrs::sdl::parse_scene(&file, Default::default()).unwrap();
    let t2 = Instant::now();
    let built = povrs::scene::build_scene(&file, ast).unwrap();
    let t3 = Instant::now();
    let agg = povrs::accel::Aggregate::build(&built.scene.objects);
    let t4 = Instant::now();
    let tris: usize = built.scene.objects.iter().map(|o| match &o.shape { povrs::scene::Shape::Mesh(m) => m.triangles.len(), _ => 1 }).sum();
    let mesh_bytes: usize = built.scene.objects.iter().map(|o| match &o.shape { povrs::scene::Shape::Mesh(m) => m.heap_bytes(), _ => 0 }).sum();
    println!("read {:.3}s parse {:.3}s ({:.0} MB/s) build {:.3}s bvh {:.3}s; {} tris, mesh {:.1} B/tri, bvh {:.1} B/tri",
        (t1-t0).as_secs_f64(), (t2-t1).as_secs_f64(), file.text.len() as f64 / 1e6 / (t2-t1).as_secs_f64(), (t3-t2).as_secs_f64(), (t4-t3).as_secs_f64(),
        tris, mesh_bytes as f64 / tris as f64, agg.heap_bytes() as f64 / tris as f64);
}
