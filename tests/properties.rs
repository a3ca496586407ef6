//! Property tests of the numeric core: traced colours are never NaN or infinite, whatever
//! the scene's numbers; transforms and their inverses round-trip.

use glam::DVec3;
use povrs::render::trace::Tracer;
use povrs::scene::geometry::Ray;
use povrs::scene::transform::Transform;
use povrs::sdl::ast::TransformOp;
use proptest::prelude::*;

fn vec3(range: std::ops::Range<f64>) -> impl Strategy<Value = DVec3> {
    (range.clone(), range.clone(), range).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// A scale factor away from zero, of either sign.
fn factor() -> impl Strategy<Value = f64> {
    (0.1f64..10.0, any::<bool>()).prop_map(|(f, neg)| if neg { -f } else { f })
}

fn op() -> impl Strategy<Value = TransformOp> {
    prop_oneof![
        (factor(), factor(), factor())
            .prop_map(|(x, y, z)| TransformOp::Scale(DVec3::new(x, y, z))),
        vec3(-720.0..720.0).prop_map(TransformOp::Rotate),
        vec3(-100.0..100.0).prop_map(TransformOp::Translate),
    ]
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() <= 1e-6 * (1.0 + a.length().max(b.length()))
}

/// One sphere of a random scene: centre, radius (zero included), colour with filter and
/// transmit (fully transparent included), finish numbers and a transform.
fn sphere() -> impl Strategy<Value = String> {
    (
        vec3(-3.0..3.0),
        prop_oneof![Just(0.0), 0.0f64..3.0],
        vec3(0.0..2.0),
        prop_oneof![Just(0.0), Just(1.0), 0.0f64..1.0],
        prop_oneof![Just(0.0), Just(1.0), 0.0f64..1.0],
        (0.0f64..2.0, 0.0f64..2.0, 0.0f64..1.0, 0.001f64..1.0),
        op(),
    )
        .prop_map(|(c, r, rgb, f, t, (phong, spec, amb, rough), op)| {
            let transform = match op {
                TransformOp::Scale(v) => format!("scale <{}, {}, {}>", v.x, v.y, v.z),
                TransformOp::Rotate(v) => format!("rotate <{}, {}, {}>", v.x, v.y, v.z),
                TransformOp::Translate(v) => format!("translate <{}, {}, {}>", v.x, v.y, v.z),
                TransformOp::Matrix(_) => unreachable!("op() makes none"),
            };
            format!(
                "sphere {{ <{}, {}, {}>, {r} pigment {{ rgbft <{}, {}, {}, {f}, {t}> }} \
                 finish {{ phong {phong} specular {spec} roughness {rough} ambient {amb} metallic }} {transform} }}\n",
                c.x, c.y, c.z, rgb.x, rgb.y, rgb.z
            )
        })
}

fn scene_text() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(sphere(), 1..12),
        vec3(-10.0..10.0),
        prop_oneof![Just(DVec3::ZERO), vec3(-2.0..2.0)],
        any::<bool>(),
    )
        .prop_map(|(spheres, light, direction, new_gamma)| {
            let mut s = String::new();
            if new_gamma {
                s += "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n";
            }
            s += &format!(
                "camera {{ location <0, 0, -8> direction <{}, {}, {}> }}\n",
                direction.x, direction.y, direction.z
            );
            s += &format!(
                "light_source {{ <{}, {}, {}> rgb 1 }}\nlight_source {{ <0, 5, -5> rgb <0.5, 0.2, 0.1> shadowless }}\n",
                light.x, light.y, light.z
            );
            s.extend(spheres);
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn transforms_round_trip(ops in prop::collection::vec(op(), 1..6), p in vec3(-50.0..50.0), v in vec3(-5.0..5.0)) {
        let t = ops.iter().fold(Transform::IDENTITY, |acc, op| acc.then(&Transform::from_op(op)));
        prop_assert!(close(t.inverse_point(t.point(p)), p));
        prop_assert!(close(t.point(t.inverse_point(p)), p));
        prop_assert!(close(t.inverse_vector(t.vector(v)), v));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn traced_colours_are_finite(text in scene_text(), dirs in prop::collection::vec(vec3(-1.0..1.0), 16)) {
        let options = povrs::RenderOptions { width: 16, height: 12, ..Default::default() };
        let loaded = povrs::load_source("prop.pov", &text, &options).unwrap();
        let scene = &loaded.scene;
        let tracer = Tracer::new(scene);
        // Camera rays (the camera's direction may be zero) and rays in any direction.
        for (sx, sy) in [(0.0, 0.0), (7.5, 5.5), (15.0, 11.0), (3.25, 9.75)] {
            let Some(ray) = scene.camera.ray(sx, sy, 16.0, 12.0) else { continue };
            let c = tracer.trace_primary(&ray);
            prop_assert!(c.is_finite(), "camera ray {ray:?} gave {c:?}");
        }
        for d in dirs {
            if d.length() < 1e-6 {
                continue;
            }
            let ray = Ray::new(DVec3::new(0.0, 0.0, -8.0), d.normalize());
            let c = tracer.trace_primary(&ray);
            prop_assert!(c.is_finite(), "ray {ray:?} gave {c:?}");
        }
    }
}

/// One plain data vector written in one of the forms the parallel list reader takes:
/// signs, exponents, leading or trailing dots, any spacing.
fn data_vector() -> impl Strategy<Value = String> {
    let number = (
        prop_oneof![Just(""), Just("-"), Just("+")],
        0u32..100_000,
        0u32..1000,
        prop_oneof![Just(""), Just("e-3"), Just("E2"), Just("e+1")],
        0u8..3,
    )
        .prop_map(|(sign, int, frac, exp, form)| match form {
            0 => format!("{sign}{int}{exp}"),
            1 => format!("{sign}{int}.{frac}{exp}"),
            _ => format!("{sign}.{frac}{exp}"),
        });
    let space = prop_oneof![Just(""), Just(" "), Just("\n"), Just("\t ")];
    (number.clone(), number.clone(), number, space.clone(), space)
        .prop_map(|(x, y, z, a, b)| format!("<{a}{x},{b}{y}{a},{z}{b}>"))
}

/// The `vertex_vectors` of `mesh2 { }` scene text with these items.
fn mesh2_vertices(items: &[String], after_last: &str) -> Vec<glam::Vec3> {
    let text = format!(
        "mesh2 {{ vertex_vectors {{ {}, {}{after_last} }} face_indices {{ 1, <0, 1, 2> }} }}",
        items.len(),
        items.join(",\n")
    );
    let file = povrs::sdl::SourceFile::new("p.pov", &text);
    let scene = povrs::sdl::parse_scene(&file, povrs::sdl::ParseContext::default())
        .unwrap_or_else(|e| panic!("{e}"));
    match &scene.items[0].value {
        povrs::sdl::ast::Item::Object(o) => match &o.shape {
            povrs::sdl::ast::ShapeNode::Mesh2(m) => m.vertices.clone(),
            other => panic!("not a mesh2: {other:?}"),
        },
        other => panic!("not an object: {other:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// Long data lists are read in parallel; the values are those of the item-by-item
    /// reading (which a comment before the closing brace forces).
    #[test]
    fn parallel_list_reading_equals_item_by_item(
        items in proptest::collection::vec(data_vector(), 4096..6000),
        trailing_comma in any::<bool>(),
    ) {
        let end = if trailing_comma { "," } else { "" };
        let bulk = mesh2_vertices(&items, end);
        let serial = mesh2_vertices(&items, &format!("{end} // end\n"));
        prop_assert_eq!(bulk.len(), items.len());
        prop_assert_eq!(bulk, serial);
    }
}
