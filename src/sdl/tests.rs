//! Parser tests: every accepted form, and errors with their positions.

use glam::DVec3;

use super::ast::*;
use super::{ParseContext, SourceFile, parse_scene};

fn parse(src: &str) -> SceneFile {
    let f = SourceFile::new("t.pov", src);
    match parse_scene(&f, ParseContext::default()) {
        Ok(s) => s,
        Err(e) => panic!("unexpected error: {e}"),
    }
}

/// Parses and returns `(line, column, message)` of the error.
fn error(src: &str) -> (usize, usize, String) {
    let f = SourceFile::new("t.pov", src);
    match parse_scene(&f, ParseContext::default()) {
        Ok(_) => panic!("expected an error for {src:?}"),
        Err(e) => (e.line, e.column, e.message.clone()),
    }
}

fn sphere(src: &str) -> ObjectNode {
    match &parse(src).items[0].value {
        Item::Object(o) => o.clone(),
        other => panic!("not an object: {other:?}"),
    }
}

/// The colour of `pigment { ... }` in `sphere { 0, 1 pigment { <colour> } }`.
fn pigment_colour(colour: &str) -> [f64; 5] {
    let o = sphere(&format!("sphere {{ 0, 1 pigment {{ {colour} }} }}"));
    match &o.modifiers[0].value {
        ObjectModifier::Pigment(p) => match p.items[0].value {
            PigmentItem::Colour(c) => c.0,
            ref other => panic!("{other:?}"),
        },
        other => panic!("{other:?}"),
    }
}

fn declared_float(expr: &str) -> f64 {
    // Use the value as a sphere radius to read it back.
    let o = sphere(&format!("#declare V = {expr};\nsphere {{ 0, V }}"));
    let ShapeNode::Sphere { radius, .. } = o.shape else {
        panic!("not a sphere")
    };
    radius
}

fn vector(expr: &str) -> DVec3 {
    let o = sphere(&format!("sphere {{ {expr}, 1 }}"));
    let ShapeNode::Sphere { center, .. } = o.shape else {
        panic!("not a sphere")
    };
    center
}

#[test]
fn vector_commas_are_optional() {
    assert_eq!(vector("< -1 0 0 >"), DVec3::new(-1.0, 0.0, 0.0));
    assert_eq!(vector("<1 2, 3>"), DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(
        vector("<pi (2) sqrt(4)>"),
        DVec3::new(std::f64::consts::PI, 2.0, 2.0)
    );
    // A minus after a component is a subtraction, as in POV-Ray.
    assert_eq!(vector("<1 -1, 2, 3>"), DVec3::new(0.0, 2.0, 3.0));
}

#[test]
fn version_and_global_settings() {
    let s = parse(
        "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb <0.5,0.6,0.7> }",
    );
    assert_eq!(s.version, Some(3.7));
    let Item::GlobalSettings(g) = &s.items[0].value else {
        panic!()
    };
    assert_eq!(g[0].value, GlobalSetting::AssumedGamma(1.0));
    assert_eq!(g[1].value, GlobalSetting::AmbientLight([0.5, 0.6, 0.7]));
}

#[test]
fn background_and_camera() {
    let s = parse(
        "background { color rgb <1, 1, 1> }\n\
         camera { perspective location <0,0,-3> look_at 0 direction z up y right x*4/3 sky y angle 60 rotate <0,10,0> }",
    );
    assert_eq!(
        s.items[0].value,
        Item::Background(ColourValue::rgb(1.0, 1.0, 1.0))
    );
    let Item::Camera(items) = &s.items[1].value else {
        panic!()
    };
    let items: Vec<_> = items.iter().map(|i| i.value.clone()).collect();
    assert_eq!(
        items,
        vec![
            CameraItem::Type(CameraType::Perspective),
            CameraItem::Location(DVec3::new(0.0, 0.0, -3.0)),
            CameraItem::LookAt(DVec3::ZERO),
            CameraItem::Direction(DVec3::Z),
            CameraItem::Up(DVec3::Y),
            CameraItem::Right(DVec3::new(4.0 / 3.0, 0.0, 0.0)),
            CameraItem::Sky(DVec3::Y),
            CameraItem::Angle(60.0),
            CameraItem::Transform(TransformOp::Rotate(DVec3::new(0.0, 10.0, 0.0))),
        ]
    );
}

#[test]
fn light_source_with_modifiers() {
    let s = parse(
        "light_source { <1,2,3>, color rgb <1,0.5,0> fade_distance 4 fade_power 2 shadowless translate x }",
    );
    let Item::LightSource(l) = &s.items[0].value else {
        panic!()
    };
    assert_eq!(l.location, DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(l.colour, ColourValue::rgb(1.0, 0.5, 0.0));
    assert_eq!((l.fade_distance, l.fade_power), (Some(4.0), Some(2.0)));
    assert!(l.shadowless);
    assert_eq!(l.transforms, vec![TransformOp::Translate(DVec3::X)]);
    // Without a colour the light is white; the comma is optional.
    let s = parse("light_source { 0 }");
    let Item::LightSource(l) = &s.items[0].value else {
        panic!()
    };
    assert_eq!(l.colour, ColourValue::rgb(1.0, 1.0, 1.0));
}

#[test]
fn spotlight_defaults_and_order_rules() {
    let light = |src: &str| {
        let s = parse(src);
        let Item::LightSource(l) = &s.items[0].value else {
            panic!()
        };
        l.clone()
    };
    // `spotlight` sets radius 30 and falloff 45 (as cosines) and tightness 0.
    let l = light("light_source { 0 spotlight }");
    assert_eq!(l.kind, LightKind::Spot);
    assert_eq!(l.radius, (30f64 * 0.017_453_292_519_943_295).cos());
    assert_eq!(l.falloff, (45f64 * 0.017_453_292_519_943_295).cos());
    assert_eq!(l.point_at, DVec3::Z);
    let l = light("light_source { 0 spotlight radius 10 falloff 20 tightness 5 point_at y }");
    assert_eq!(l.radius, (10f64 * 0.017_453_292_519_943_295).cos());
    assert_eq!((l.tightness, l.point_at), (5.0, DVec3::Y));
    // A cylinder keeps its radii as they are and is parallel.
    let l = light("light_source { 0 cylinder radius 2 }");
    assert_eq!(
        (l.kind, l.radius, l.falloff, l.parallel),
        (LightKind::Cylinder, 2.0, 1.0, true)
    );
    // `shadowless` is a light type: it replaces a spotlight, and a later one replaces it.
    let l = light("light_source { 0 spotlight shadowless }");
    assert_eq!((l.kind, l.shadowless), (LightKind::Point, true));
    let l = light("light_source { 0 shadowless spotlight }");
    assert_eq!((l.kind, l.shadowless), (LightKind::Spot, false));
    let l = light("light_source { 0 area_light x, z, 3, 2 adaptive 1 jitter circular orient }");
    let a = l.area.unwrap();
    assert_eq!((a.size1, a.size2, l.adaptive), (3, 2, 1));
    assert!(l.jitter && l.circular && l.orient && !l.area_illumination);
    assert!(l.media_interaction && !l.media_attenuation);
}

#[test]
fn light_group_holds_objects_lights_and_global_lights() {
    let s = parse(
        "light_group { sphere { 0, 1 } light_source { y } light_source { x } global_lights translate x }",
    );
    let Item::Object(o) = &s.items[0].value else {
        panic!()
    };
    let ShapeNode::LightGroup(g) = &o.shape else {
        panic!()
    };
    assert_eq!((g.children.len(), g.lights.len()), (1, 2));
    assert!(g.global_lights);
    assert_eq!(o.modifiers.len(), 1);
}

#[test]
fn every_colour_form() {
    assert_eq!(
        pigment_colour("rgb <0.1,0.2,0.3>"),
        [0.1, 0.2, 0.3, 0.0, 0.0]
    );
    assert_eq!(pigment_colour("rgb 1"), [1.0, 1.0, 1.0, 0.0, 0.0]);
    assert_eq!(
        pigment_colour("color rgb <1,0,0>"),
        [1.0, 0.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        pigment_colour("colour rgb <0,1,0>"),
        [0.0, 1.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(
        pigment_colour("color red 0.5 green 0.25 blue 1"),
        [0.5, 0.25, 1.0, 0.0, 0.0]
    );
    assert_eq!(
        pigment_colour("rgbf <1,1,1,0.5>"),
        [1.0, 1.0, 1.0, 0.5, 0.0]
    );
    assert_eq!(
        pigment_colour("rgbt <1,1,1,0.5>"),
        [1.0, 1.0, 1.0, 0.0, 0.5]
    );
    assert_eq!(
        pigment_colour("rgbft <1,1,1,0.25,0.5>"),
        [1.0, 1.0, 1.0, 0.25, 0.5]
    );
    assert_eq!(
        pigment_colour("color rgb 1 filter 0.3"),
        [1.0, 1.0, 1.0, 0.3, 0.0]
    );
    // A float promoted to a colour sets all five channels.
    assert_eq!(pigment_colour("color 0.5"), [0.5; 5]);
    // A vector is red, green, blue.
    assert_eq!(
        pigment_colour("color <0.1,0.2,0.3>"),
        [0.1, 0.2, 0.3, 0.0, 0.0]
    );
    // Arithmetic inside the vector.
    assert_eq!(pigment_colour("rgb <1,1,1>*0.5"), [0.5, 0.5, 0.5, 0.0, 0.0]);
}

#[test]
fn declared_colours_floats_and_vectors() {
    let o = sphere(
        "#declare R = 0.5;\n#declare C = <1, 2, 3>;\n#local Col = rgb <0.2, 0.4, 0.6>;\n\
         sphere { C, R*2 pigment { Col } }",
    );
    assert_eq!(
        o.shape,
        ShapeNode::Sphere {
            center: DVec3::new(1.0, 2.0, 3.0),
            radius: 1.0
        }
    );
    let ObjectModifier::Pigment(p) = &o.modifiers[0].value else {
        panic!()
    };
    assert_eq!(
        p.items[0].value,
        PigmentItem::Colour(ColourValue::rgb(0.2, 0.4, 0.6))
    );
    // A declared colour after `color`.
    assert_eq!(
        pigment_colour("color rgb <0.2,0.4,0.6>"),
        [0.2, 0.4, 0.6, 0.0, 0.0]
    );
}

#[test]
fn expressions() {
    assert_eq!(declared_float("1 + 2 * 3"), 7.0);
    assert_eq!(declared_float("(1 + 2) * 3"), 9.0);
    assert_eq!(declared_float("-2 - -3"), 1.0);
    assert_eq!(declared_float("8 / 4 / 2"), 1.0);
    assert_eq!(declared_float("pi"), std::f64::consts::PI);
    assert_eq!(declared_float("image_width / image_height"), 800.0 / 600.0);
    assert_eq!(declared_float("sqrt(16) + max(1, 5, 2)"), 9.0);
    assert_eq!(vector("<1, 2, 3> * 2 + x"), DVec3::new(3.0, 4.0, 6.0));
    assert_eq!(vector("-y"), DVec3::NEG_Y);
    assert_eq!(vector("2"), DVec3::splat(2.0));
    assert_eq!(vector("<1, 2>"), DVec3::new(1.0, 2.0, 0.0));
    assert_eq!(vector("z*(1+1)"), DVec3::new(0.0, 0.0, 2.0));
}

#[test]
fn finish_texture_and_transforms() {
    let o = sphere(
        "sphere { 0, 1\n\
           texture { pigment { rgb 1 } finish { ambient 0.2 diffuse 0.7 brilliance 2 phong 1 phong_size 10 specular 0.5 roughness 0.1 metallic } scale 2 }\n\
           scale <1, 2, 1> rotate 45*y translate <1, 0, 0> no_shadow }",
    );
    let ObjectModifier::Texture(t) = &o.modifiers[0].value else {
        panic!()
    };
    let TextureItem::Finish(f) = &t.items[1].value else {
        panic!()
    };
    let items: Vec<_> = f.items.iter().map(|i| i.value).collect();
    assert_eq!(
        items,
        vec![
            FinishItem::Ambient([0.2; 3]),
            FinishItem::Diffuse(0.7, 0.0),
            FinishItem::Brilliance(2.0),
            FinishItem::Phong(1.0),
            FinishItem::PhongSize(10.0),
            FinishItem::Specular(0.5),
            FinishItem::Roughness(0.1),
            FinishItem::Metallic(1.0),
        ]
    );
    assert_eq!(
        t.items[2].value,
        TextureItem::Transform(TransformOp::Scale(DVec3::splat(2.0)))
    );
    let mods: Vec<_> = o.modifiers[1..].iter().map(|m| m.value.clone()).collect();
    assert_eq!(
        mods,
        vec![
            ObjectModifier::Transform(TransformOp::Scale(DVec3::new(1.0, 2.0, 1.0))),
            ObjectModifier::Transform(TransformOp::Rotate(DVec3::new(0.0, 45.0, 0.0))),
            ObjectModifier::Transform(TransformOp::Translate(DVec3::X)),
            ObjectModifier::NoShadow,
        ]
    );
}

#[test]
fn metallic_with_amount_and_ambient_colour() {
    let o = sphere("sphere { 0, 1 finish { metallic 0.5 ambient rgb <0.1, 0.2, 0.3> } }");
    let ObjectModifier::Finish(f) = &o.modifiers[0].value else {
        panic!()
    };
    assert_eq!(f.items[0].value, FinishItem::Metallic(0.5));
    assert_eq!(f.items[1].value, FinishItem::Ambient([0.1, 0.2, 0.3]));
}

#[test]
fn comments_are_skipped() {
    let s = parse("// line\n/* block /* nested */ */ sphere { 0, 1 } // end");
    assert_eq!(s.items.len(), 1);
}

#[test]
fn errors_name_line_column_and_expectation() {
    let (l, c, m) = error("sphere { 0, 1\n  pigment { rgb 1 }\n  foo\n}");
    assert_eq!((l, c), (3, 3));
    assert!(m.contains("expected an object modifier"), "{m}");
    assert!(m.contains("`foo`"), "{m}");

    // Unclosed brace: reported at the end of the file.
    let (l, _, m) = error("sphere { 0, 1\n");
    assert_eq!(l, 2);
    assert!(m.contains("missing `}`"), "{m}");

    // A known POV-Ray keyword that is not implemented says so by name.
    let (l, c, m) = error("media { absorption rgb 0.1 }");
    assert_eq!((l, c), (1, 1));
    assert!(
        m.contains("`media` is a POV-Ray keyword that povrs does not support yet"),
        "{m}"
    );
    // Polynomial shapes: a wrong coefficient count or order is located.
    let (l, c, m) = error("cubic { <1, 2, 3> }");
    assert_eq!((l, c), (1, 9));
    assert!(m.contains("takes 20 coefficients, this one has 3"), "{m}");
    let (_, c, m) = error("poly { 1, <1, 2, 3, 4> }");
    assert_eq!(c, 8);
    assert!(m.contains("order of a poly must be 2 to 35"), "{m}");
    let (_, _, m) = error("sphere { 0, 1 pigment { photons } }");
    assert!(m.contains("`photons`"), "{m}");
    let (_, _, m) = error("#include \"no-such-file.inc\"");
    assert!(m.contains("cannot open include file"), "{m}");
    let (_, _, m) = error("#fopen F \"no-such-data-file.txt\" read");
    assert!(m.contains("cannot open"), "{m}");

    // Wrong kind of value.
    let (l, c, m) = error("sphere { 0, <1,2,3> }");
    assert_eq!((l, c), (1, 13));
    assert!(m.contains("expected a float, found a vector"), "{m}");

    // Undeclared identifier.
    let (_, c, m) = error("sphere { Centre, 1 }");
    assert_eq!(c, 10);
    assert!(m.contains("undeclared identifier `Centre`"), "{m}");

    // A sixth vector component (the commas are optional, the count is not).
    let (_, c, m) = error("sphere { <1, 2, 3, 4, 5 6>, 1 }");
    assert_eq!(c, 25);
    assert!(m.contains("`,` or `>`"), "{m}");

    // Missing semicolon after #declare.
    let (l, _, m) = error("#declare A = 1\nsphere { 0, A }");
    assert_eq!(l, 2);
    assert!(m.contains("`;`"), "{m}");

    // Camera type not first.
    let (_, _, m) = error("camera { location 0 perspective }");
    assert!(m.contains("must come first"), "{m}");

    // Division by zero and a bad character.
    let (_, _, m) = error("#declare A = 1/0;");
    assert!(m.contains("division by zero"), "{m}");
    let (l, c, _) = error("sphere { 0, 1 }\n  @");
    assert_eq!((l, c), (2, 3));

    // Empty file is fine (an empty scene); a stray closing brace is not.
    assert!(parse("").items.is_empty());
    let (_, _, m) = error("}");
    assert!(m.contains("a scene statement"), "{m}");
}

// ----- meshes ----------------------------------------------------------------------------

#[test]
fn triangles_and_smooth_triangles() {
    let s = parse(
        "triangle { <0,0,0>, <1,0,0>, <0,1,0> pigment { rgb 1 } }\n\
         smooth_triangle { <0,0,0>, z, <1,0,0> z, <0,1,0>, <0,1,1> translate x }",
    );
    let Item::Object(t) = &s.items[0].value else {
        panic!()
    };
    assert_eq!(
        t.shape,
        ShapeNode::Triangle {
            points: [DVec3::ZERO, DVec3::X, DVec3::Y]
        }
    );
    let Item::Object(st) = &s.items[1].value else {
        panic!()
    };
    let ShapeNode::SmoothTriangle { normals, .. } = &st.shape else {
        panic!()
    };
    assert_eq!(normals[2], DVec3::new(0.0, 1.0, 1.0));
    assert_eq!(st.modifiers.len(), 1);
}

#[test]
fn mesh_with_triangles_uv_and_inside_vector() {
    let o = sphere(
        "mesh { triangle { 0, x, y uv_vectors <0,0>, <1,0>, <0,1> }\n\
           smooth_triangle { 0, z, x, z, y, z }\n\
           inside_vector <0, 0, 1> pigment { rgb 1 } scale 2 }",
    );
    let ShapeNode::Mesh(m) = &o.shape else {
        panic!()
    };
    assert_eq!(m.triangles.len(), 2);
    assert!(m.triangles[0].uvs.is_some() && m.triangles[0].normals.is_none());
    assert!(m.triangles[1].normals.is_some());
    assert_eq!(m.inside_vector, Some(DVec3::Z));
    assert_eq!(o.modifiers.len(), 2);
}

#[test]
fn mesh2_sections_and_defaults() {
    let o = sphere(
        "mesh2 {\n\
           vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }\n\
           normal_vectors { 4, z, z, <0,0,2>, z }\n\
           uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }\n\
           texture_list { 2, texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }\n\
           face_indices { 2, <0,1,2>, 1, <0,2,3> }\n\
           normal_indices { 1, <0,1,2> }\n\
           uv_indices { 2, <0,1,2>, <0,2,3> }\n\
           inside_vector y\n\
         }",
    );
    let ShapeNode::Mesh2(m) = &o.shape else {
        panic!()
    };
    assert_eq!(m.vertices.len(), 4);
    // Normals are normalised as read.
    assert_eq!(m.normals[2], glam::Vec3::Z);
    assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3]]);
    assert_eq!(m.face_textures, vec![1, -1]);
    assert_eq!(m.normal_indices.as_ref().unwrap().len(), 1);
    assert_eq!(m.uv_indices.as_ref().unwrap().len(), 2);
    assert_eq!(m.textures.len(), 2);
    // Expressions work in the data lists too (the general path).
    let o = sphere(
        "mesh2 { vertex_vectors { 3, 0, x*2, <0, 1+1, 0> } face_indices { 1, <0, 1, 1+1> } }",
    );
    let ShapeNode::Mesh2(m) = &o.shape else {
        panic!()
    };
    assert_eq!(m.vertices[1], glam::Vec3::new(2.0, 0.0, 0.0));
    assert_eq!(m.faces[0], [0, 1, 2]);
}

#[test]
fn mesh2_errors_are_located() {
    // Index out of range.
    let (l, c, m) =
        error("mesh2 {\n vertex_vectors { 3, 0, x, y }\n face_indices { 1, <0, 1, 3> }\n}");
    assert_eq!((l, c), (3, 20));
    assert!(m.contains("vertex index 3 is out of range"), "{m}");
    // Fewer items than the count.
    let (l, _, m) =
        error("mesh2 {\n vertex_vectors { 4, 0, x, y }\n face_indices { 1, <0,1,2> } }");
    assert_eq!(l, 2);
    assert!(m.contains("declares 4 item(s) but only 3"), "{m}");
    // More items than the count.
    let (_, _, m) = error("mesh2 { vertex_vectors { 2, 0, x, y } face_indices { 1, <0,1,2> } }");
    assert!(m.contains("declares 2 item(s) but more follow"), "{m}");
    // Missing sections.
    let (_, _, m) = error("mesh2 { face_indices { 1, <0,1,2> } }");
    assert!(m.contains("vertex_vectors"), "{m}");
    let (_, _, m) = error("mesh2 { vertex_vectors { 3, 0, x, y } }");
    assert!(m.contains("face_indices"), "{m}");
    // Normals that are neither per vertex nor indexed.
    let (_, _, m) = error(
        "mesh2 { vertex_vectors { 3, 0, x, y } normal_vectors { 2, z, z } face_indices { 1, <0,1,2> } }",
    );
    assert!(m.contains("no `normal_indices`"), "{m}");
    // uv_indices count must match the faces.
    let (_, _, m) = error(
        "mesh2 { vertex_vectors { 3, 0, x, y } uv_vectors { 2, 0, 1 } face_indices { 1, <0,1,2> } uv_indices { 2, <0,0,0>, <0,0,0> } }",
    );
    assert!(m.contains("one entry per face"), "{m}");
    // Texture index out of range.
    let (_, _, m) = error("mesh2 { vertex_vectors { 3, 0, x, y } face_indices { 1, <0,1,2>, 0 } }");
    assert!(m.contains("texture index 0 is out of range"), "{m}");
    // A mesh with no triangles.
    let (_, _, m) = error("mesh { pigment { rgb 1 } }");
    assert!(m.contains("at least one triangle"), "{m}");
}

#[test]
fn degenerate_triangles_warn_and_are_skipped() {
    let f = SourceFile::new(
        "t.pov",
        "mesh { triangle { 0, x, y } triangle { 0, x, x*2 } }\ntriangle { 0, y, y*3 }",
    );
    let ast = parse_scene(&f, ParseContext::default()).unwrap();
    let built = crate::scene::build_scene(&f, ast).unwrap();
    assert_eq!(built.scene.objects.len(), 1);
    let messages: Vec<String> = built.warnings.iter().map(|w| w.to_string()).collect();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("1 degenerate triangle(s) in mesh skipped")),
        "{messages:?}"
    );
    assert!(
        messages
            .iter()
            .any(|m| m.starts_with("t.pov:2:1") && m.contains("degenerate triangle")),
        "{messages:?}"
    );
}

// ----- textures: patterns, colour maps, image maps, normals --------------------------------

/// The items of `pigment { ... }` in `sphere { 0, 1 pigment { <body> } }`.
fn pigment_items(body: &str) -> Vec<PigmentItem> {
    let o = sphere(&format!("sphere {{ 0, 1 pigment {{ {body} }} }}"));
    match &o.modifiers[0].value {
        ObjectModifier::Pigment(p) => p.items.iter().map(|i| i.value.clone()).collect(),
        other => panic!("{other:?}"),
    }
}

#[test]
fn texture_block_patterns_and_colour_lists() {
    assert_eq!(
        pigment_items("checker"),
        vec![PigmentItem::Pattern(PatternNode::Checker(vec![]))]
    );
    let items = pigment_items("checker rgb <1,0,0>, color red 0 green 1 blue 0 scale 2");
    assert_eq!(
        items[0],
        PigmentItem::Pattern(PatternNode::Checker(vec![
            ColourValue::rgb(1.0, 0.0, 0.0),
            ColourValue::rgb(0.0, 1.0, 0.0)
        ]))
    );
    assert_eq!(
        items[1],
        PigmentItem::Transform(TransformOp::Scale(DVec3::splat(2.0)))
    );
    let items = pigment_items("hexagon color rgb 1 color rgb 0.5, rgb 0");
    let PigmentItem::Pattern(PatternNode::Hexagon(c)) = &items[0] else {
        panic!("{items:?}")
    };
    assert_eq!(c.len(), 3);
    let items = pigment_items("brick rgb 1, rgb 0 brick_size <1,2,3> mortar 0.1");
    assert_eq!(
        items[1],
        PigmentItem::Modifier(PatternModifier::BrickSize(DVec3::new(1.0, 2.0, 3.0)))
    );
    assert_eq!(
        items[2],
        PigmentItem::Modifier(PatternModifier::Mortar(0.1))
    );
}

#[test]
fn texture_colour_maps_and_modifiers() {
    let items = pigment_items(
        "gradient y color_map { [0 color rgb 0] [0.5, rgb <1,0,0>] [1 colour red 1 green 1 blue 1] } \
         turbulence 0.5 octaves 3 omega 0.4 lambda 2.5 frequency 2 phase 0.1 noise_generator 3 sine_wave",
    );
    assert_eq!(
        items[0],
        PigmentItem::Pattern(PatternNode::Gradient(DVec3::Y))
    );
    let PigmentItem::ColourMap(m) = &items[1] else {
        panic!("{items:?}")
    };
    assert_eq!(m.len(), 3);
    assert_eq!(m[1], (0.5, ColourValue::rgb(1.0, 0.0, 0.0)));
    assert_eq!(
        &items[2..],
        &[
            PigmentItem::Modifier(PatternModifier::Turbulence(DVec3::splat(0.5))),
            PigmentItem::Modifier(PatternModifier::Octaves(3.0)),
            PigmentItem::Modifier(PatternModifier::Omega(0.4)),
            PigmentItem::Modifier(PatternModifier::Lambda(2.5)),
            PigmentItem::Modifier(PatternModifier::Frequency(2.0)),
            PigmentItem::Modifier(PatternModifier::Phase(0.1)),
            PigmentItem::Modifier(PatternModifier::NoiseGenerator(3.0)),
            PigmentItem::Modifier(PatternModifier::Wave(WaveNode::Sine)),
        ]
    );
    for p in ["bozo", "spotted", "granite", "marble", "agate"] {
        assert!(
            matches!(pigment_items(p)[0], PigmentItem::Pattern(_)),
            "{p}"
        );
    }
    let s = parse("global_settings { noise_generator 1 }");
    let Item::GlobalSettings(g) = &s.items[0].value else {
        panic!()
    };
    assert_eq!(g[0].value, GlobalSetting::NoiseGenerator(1.0));
}

#[test]
fn texture_image_maps() {
    let items = pigment_items(
        "image_map { gif \"planisphere.gif\" map_type 1 interpolate 2 once filter all 0.2 transmit all 0.3 }",
    );
    let PigmentItem::Pattern(PatternNode::ImageMap(im)) = &items[0] else {
        panic!("{items:?}")
    };
    assert_eq!(im.format, "gif");
    assert_eq!(im.file, "planisphere.gif");
    assert_eq!(
        (
            im.map_type,
            im.interpolate,
            im.once,
            im.filter_all,
            im.transmit_all
        ),
        (Some(1.0), Some(2.0), true, Some(0.2), Some(0.3))
    );
    // Without a type keyword the extension decides.
    let items = pigment_items("image_map { \"a.jpg\" }");
    let PigmentItem::Pattern(PatternNode::ImageMap(im)) = &items[0] else {
        panic!()
    };
    assert_eq!(im.format, "jpeg");
}

#[test]
fn texture_normals() {
    let o = sphere(
        "sphere { 0, 1 texture { pigment { rgb 1 } normal { bumps 0.3 scale 0.2 } } normal { ripples frequency 3 phase 0.5 turbulence 0.2 } }",
    );
    let ObjectModifier::Texture(t) = &o.modifiers[0].value else {
        panic!()
    };
    let TextureItem::Normal(n) = &t.items[1].value else {
        panic!("{t:?}")
    };
    assert_eq!(
        n.items[0].value,
        NormalItem::Pattern(NormalPatternNode::Bumps, Some(0.3))
    );
    assert_eq!(
        n.items[1].value,
        NormalItem::Transform(TransformOp::Scale(DVec3::splat(0.2)))
    );
    let ObjectModifier::Normal(n) = &o.modifiers[1].value else {
        panic!()
    };
    assert_eq!(
        n.items[0].value,
        NormalItem::Pattern(NormalPatternNode::Ripples, None)
    );
    assert_eq!(n.items.len(), 4);
    let o = sphere("sphere { 0, 1 normal { granite 0.4 no_bump_scale } }");
    let ObjectModifier::Normal(n) = &o.modifiers[0].value else {
        panic!()
    };
    assert_eq!(
        n.items[0].value,
        NormalItem::Pattern(NormalPatternNode::Value(PatternNode::Granite), Some(0.4))
    );
    assert_eq!(n.items[1].value, NormalItem::NoBumpScale);
    for k in [
        "bumps", "dents", "wrinkles", "ripples", "waves", "bozo", "spotted", "marble", "agate",
    ] {
        sphere(&format!("sphere {{ 0, 1 normal {{ {k} }} }}"));
    }
}

#[test]
fn texture_errors_are_located() {
    // An unsupported pattern or normal is named.
    let (_, c, m) = error("sphere { 0, 1 pigment { photons } }");
    assert_eq!(c, 25);
    assert!(m.contains("`photons` is a POV-Ray keyword"), "{m}");
    let (_, _, m) = error("sphere { 0, 1 normal { photons } }");
    assert!(m.contains("`photons`"), "{m}");
    // Out-of-range tiling and pavement options are POV-Ray's errors, located.
    let (_, c, m) = error("sphere { 0, 1 pigment { tiling 28 } }");
    assert_eq!(c, 32);
    assert!(m.contains("Tiling number must be between 1 and 27."), "{m}");
    // POV-Ray's pattern functions have neither (its pigment functions have both).
    let (_, c, m) = error("#declare F = function { pattern { tiling 3 } }");
    assert_eq!(c, 35);
    assert!(
        m.contains("No matching } in 'pattern', tiling found"),
        "{m}"
    );
    for (src, message) in [
        (
            "sphere { 0, 1 pigment { pavement number_of_sides 5 } }",
            "number_of_sides of pavement must be 3, 4 or 6.",
        ),
        (
            "sphere { 0, 1 normal { pavement number_of_tiles 3 pattern 3 } }",
            "max per tile:(1,1,1,3,4,12)",
        ),
        (
            "sphere { 0, 1 pigment { bozo number_of_tiles 2 } }",
            "`number_of_tiles` can only be used with pavement",
        ),
        (
            "sphere { 0, 1 pigment { mandel 20 exterior 1 } }",
            "takes a type and a factor",
        ),
    ] {
        let f = SourceFile::new("t.pov", src);
        let ast = parse_scene(&f, ParseContext::default()).unwrap();
        let e = crate::scene::build_scene(&f, ast).unwrap_err();
        assert!(e.message.contains(message), "{src}: {}", e.message);
        assert_eq!(e.line, 1);
    }
    let (_, _, m) = error("sphere { 0, 1 pigment { image_map { png \"a.png\" map_type 3 } } }");
    assert!(m.contains("map_type 3"), "{m}");
    let (_, _, m) = error("sphere { 0, 1 pigment { image_map { png \"a.png\" filter 3, } } }");
    assert!(m.contains("expected"), "{m}");
    let (_, _, m) = error("global_settings { noise_generator 4 }");
    assert!(m.contains("1, 2 or 3"), "{m}");
    let (_, _, m) = error("sphere { 0, 1 pigment { bozo color_map { } } }");
    assert!(m.contains("at least one entry"), "{m}");
    let (_, _, m) = error("#declare bozo = 1;");
    assert!(m.contains("reserved word"), "{m}");
}

#[test]
fn texture_missing_image_is_a_located_error_naming_the_file() {
    let src = "sphere { 0, 1 pigment { image_map { png \"no-such-file.png\" } } }";
    let f = SourceFile::new("t.pov", src);
    let ast = parse_scene(&f, ParseContext::default()).unwrap();
    let e = crate::scene::build_scene(&f, ast).unwrap_err();
    assert_eq!((e.line, e.column), (1, 41));
    assert!(e.message.contains("no-such-file.png"), "{}", e.message);
    // A file that is not an image of that type.
    let dir = std::env::temp_dir().join(format!("povrs-img-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("bad.gif"), b"not a gif").unwrap();
    let src = "sphere { 0, 1 pigment { image_map { gif \"bad.gif\" } } }";
    let f = SourceFile::new("t.pov", src);
    let ast = parse_scene(&f, ParseContext::default()).unwrap();
    let files = crate::scene::build::FileResolver {
        base_dir: Some(&dir),
        ..Default::default()
    };
    let e = crate::scene::build::build_scene_with(&f, ast, &files).unwrap_err();
    assert!(e.message.contains("bad.gif"), "{}", e.message);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn uv_mapping_in_texture_and_pigment() {
    let o = sphere(
        "mesh2 { vertex_vectors { 3, 0, x, y } uv_vectors { 3, 0, <1,0>, <0,1> } face_indices { 1, <0,1,2> } texture { uv_mapping pigment { rgb 1 } } pigment { uv_mapping checker } }",
    );
    let ObjectModifier::Texture(t) = &o.modifiers[0].value else {
        panic!()
    };
    assert_eq!(t.items[0].value, TextureItem::UvMapping);
    let ObjectModifier::Pigment(p) = &o.modifiers[1].value else {
        panic!()
    };
    assert_eq!(p.items[0].value, PigmentItem::UvMapping);
    // On a shape without uv coordinates it is a located error.
    let f = SourceFile::new(
        "t.pov",
        "sphere { 0, 1\n texture { uv_mapping pigment { checker } } }",
    );
    let ast = parse_scene(&f, ParseContext::default()).unwrap();
    let e = crate::scene::build_scene(&f, ast).unwrap_err();
    assert!(e.message.contains("uv_mapping"), "{}", e.message);
    assert_eq!(e.line, 1);
}

#[test]
fn independent_errors_are_reported_together_without_cascades() {
    let f = SourceFile::new(
        "m.pov",
        "sphere { 0, 1 shiny }\nsphere { <0, 1, 0>, 1 pigment { tiling 0 } }\nfoo 3;\nsphere { 0, 1 }\n",
    );
    let e = parse_scene(&f, ParseContext::default()).unwrap_err();
    assert_eq!(e.headline().split(':').nth(1), Some("1"));
    let lines: Vec<usize> = e.others.iter().map(|o| o.line).collect();
    assert_eq!(lines, vec![2, 3], "one error per bad statement: {e:?}");
    // After a failed directive the parser stops: its name would make later errors false.
    let f = SourceFile::new("d.pov", "#declare R = 1/0;\nsphere { 0, R }\n");
    let e = parse_scene(&f, ParseContext::default()).unwrap_err();
    assert!(e.others.is_empty());
}

#[test]
fn an_unclosed_brace_points_at_the_brace() {
    let f = SourceFile::new("u.pov", "sphere { 0, 1\n  pigment { rgb 1 }\n");
    let e = parse_scene(&f, ParseContext::default()).unwrap_err();
    assert!(e.message.contains("missing `}`"));
    assert_eq!(e.related.len(), 1);
    assert_eq!(e.related[0].offset(), 7);
}

#[test]
fn non_ascii_is_accepted_only_in_comments_and_strings() {
    let latin1 = b"// caf\xe9\n/* \xe9 */ sphere { 0, 1 }\n".to_vec();
    let f = SourceFile::from_bytes("l.pov", latin1);
    assert!(f.latin1);
    assert!(parse_scene(&f, ParseContext::default()).is_ok());
    let f = SourceFile::from_bytes("l.pov", b"sphere { 0, 1 } \xe9".to_vec());
    let e = parse_scene(&f, ParseContext::default()).unwrap_err();
    assert!(
        e.headline()
            .starts_with("l.pov:1:17: byte 0xE9 is not valid here"),
        "{}",
        e.headline()
    );
    let f = SourceFile::from_bytes("u.pov", "sphere { 0, 1 } é".as_bytes().to_vec());
    assert!(!f.latin1);
    let e = parse_scene(&f, ParseContext::default()).unwrap_err();
    assert!(e.message.contains("U+00E9"), "{}", e.message);
}

/// A `mesh2` with `n` vertices on a line and `n − 2` faces, items written in varied
/// forms (signs, exponents, spacing, a trailing comma); `tweak` edits the text.
fn long_mesh2(n: usize, tweak: impl Fn(&mut String)) -> String {
    let mut s = format!("mesh2 {{ vertex_vectors {{ {n},\n");
    for i in 0..n {
        let sep = if i + 1 < n { "," } else { ",\n" };
        match i % 4 {
            0 => s += &format!("<{i}, 0.5, -1>{sep}\n"),
            1 => s += &format!("< +{}e-1 ,{}.25,  1E2 >{sep}", i * 10, i),
            2 => s += &format!("<{}.,\t-.5,0>{sep}\n", i),
            _ => s += &format!("<{i},1,2>{sep} "),
        }
    }
    s += &format!("}} face_indices {{ {},\n", n - 2);
    for i in 0..n - 2 {
        s += &format!(
            "<{}, {}, {}>{}",
            i,
            i + 1,
            i + 2,
            if i + 3 < n { ",\n" } else { "\n" }
        );
    }
    s += "} }";
    tweak(&mut s);
    s
}

fn mesh2_of(src: &str) -> Mesh2Node {
    match &parse(src).items[0].value {
        Item::Object(ObjectNode {
            shape: ShapeNode::Mesh2(m),
            ..
        }) => (**m).clone(),
        other => panic!("not a mesh2: {other:?}"),
    }
}

#[test]
fn long_mesh2_lists_read_in_parallel_equal_item_by_item_reading() {
    let n = 10_000;
    let text = long_mesh2(n, |_| {});
    let bulk = mesh2_of(&text);
    // A comment at the very end of each list sends it down the item-by-item path.
    let serial = mesh2_of(&long_mesh2(n, |s| *s = s.replace("\n}", "\n// end\n}")));
    assert_eq!(bulk.vertices.len(), n);
    assert_eq!(bulk.faces.len(), n - 2);
    assert_eq!(bulk.vertices, serial.vertices);
    assert_eq!(bulk.faces, serial.faces);
    assert_eq!(bulk.vertices[1], glam::Vec3::new(1.0, 1.25, 100.0));
    assert_eq!(bulk.vertices[2], glam::Vec3::new(2.0, -0.5, 0.0));
}

#[test]
fn long_mesh2_lists_keep_their_located_errors() {
    let n = 10_000;
    // An index out of range deep in the face list.
    let text = long_mesh2(n, |s| {
        *s = s.replace("<7000, 7001, 7002>", "<7000, 7001, 10000>")
    });
    let line = text.lines().position(|l| l.contains("10000>")).unwrap() + 1;
    let (l, _, msg) = error(&text);
    assert_eq!(l, line, "{msg}");
    assert!(msg.contains("vertex index 10000 is out of range"), "{msg}");
    // One vertex fewer than the count says.
    let text = long_mesh2(n, |s| *s = s.replacen("<9999,1,2>,\n ", "", 1));
    let (_, _, msg) = error(&text);
    assert!(
        msg.contains("declares 10000 item(s) but only 9999"),
        "{msg}"
    );
    // An expression inside the list.
    let text = long_mesh2(n, |s| {
        *s = s.replace("<400, 0.5, -1>", "<400, 0.5, -1> * 2")
    });
    let m = mesh2_of(&text);
    assert_eq!(m.vertices[400], glam::Vec3::new(800.0, 1.0, -2.0));
}

#[test]
fn sturm_only_on_polynomial_shapes() {
    let build = |src: &str| {
        let f = SourceFile::new("t.pov", src);
        let ast = parse_scene(&f, ParseContext::default()).unwrap();
        crate::scene::build_scene(&f, ast)
    };
    for ok in [
        "torus { 1, 0.25 sturm }",
        "torus { 1, 0.25 sturm off }",
        "quartic { <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
           1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, -1> sturm }",
        "poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0, -1> sturm }",
        "quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 }",
    ] {
        assert!(build(ok).is_ok(), "{ok}");
    }
    let e = build("sphere { 0, 1\n  sturm }").unwrap_err();
    assert_eq!((e.line, e.column), (2, 3));
    assert!(
        e.message.contains("`sturm` cannot be used"),
        "{}",
        e.message
    );
    let e = build("quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 sturm }").unwrap_err();
    assert!(
        e.message.contains("`sturm` cannot be used"),
        "{}",
        e.message
    );
}

#[test]
fn macros_are_called_inside_conditions() {
    // POV-Ray calls a macro met in an `#if`, `#while` or `#switch` condition.
    let s = parse(
        "#macro Pos(A) (A > 0) #end
         #if (!Pos(-1) & Pos(2)) #debug \"yes\" #else #debug \"no\" #end
         #declare N = 0;
         #while (Pos(3 - N)) #declare N = N + 1; #end
         #debug str(N, 0, 0)",
    );
    assert_eq!(s.debug, "yes3");
}

#[test]
fn object_queries_see_the_declared_geometry() {
    let s = parse(
        "#declare B = box { -1, 1 translate x }
         #declare N = <0, 0, 0>;
         #declare P = trace(B, <1, 0, -5>, z, N);
         #debug concat(vstr(3, P, \",\", 0, 1), \" \", vstr(3, N, \",\", 0, 1))
         #debug concat(\" \", str(inside(B, <1.5, 0, 0>), 0, 0), str(inside(B, <-0.5, 0, 0>), 0, 0))
         #debug concat(\" \", vstr(3, min_extent(B), \",\", 0, 1), \" \", vstr(3, max_extent(B), \",\", 0, 1))",
    );
    assert_eq!(
        s.debug,
        "1.0,0.0,-1.0 0.0,0.0,-1.0 10 0.0,-1.0,-1.0 2.0,1.0,1.0"
    );
}

/// Pattern functions (`function { pattern { … } }`), pigment and transform functions with
/// their members, called from the scene language and from other functions, against the
/// values POV-Ray 3.7.0.10 prints for them.
#[test]
fn pattern_and_pigment_functions_agree_with_povray() {
    let data = include_str!("testdata/pattern-functions.txt");
    let decls: String = data
        .lines()
        .filter(|l| l.starts_with("#declare"))
        .map(|l| format!("{l}\n"))
        .collect();
    let mut cases = 0;
    for line in data.lines().filter(|l| !l.starts_with('#')) {
        let w: Vec<&str> = line.split_whitespace().collect();
        let (call, member) = match w[0].split_once('.') {
            Some((f, m)) => (f, format!(".{m}")),
            None => (w[0], String::new()),
        };
        let src = format!(
            "{decls}#declare V = {call}({}, {}, {}){member};\nsphere {{ 0, V }}",
            w[1], w[2], w[3]
        );
        let o = sphere_last(&src);
        let want: f64 = w[4].parse().unwrap();
        assert!((o - want).abs() <= 1e-12, "{line}: got {o:.16}");
        cases += 1;
    }
    assert_eq!(cases, 166);
}

/// The radius of the last item of `src`, a sphere.
fn sphere_last(src: &str) -> f64 {
    let file = parse(src);
    match &file.items.last().unwrap().value {
        Item::Object(o) => match o.shape {
            ShapeNode::Sphere { radius, .. } => radius,
            ref other => panic!("not a sphere: {other:?}"),
        },
        other => panic!("not an object: {other:?}"),
    }
}

#[test]
fn pattern_and_pigment_function_errors() {
    let (_, _, m) = error("#declare F = function(a) { pattern { bozo } }");
    assert!(m.contains("no parameter list"), "{m}");
    let (_, _, m) = error("#declare F = function(a) { transform { scale 2 } }");
    assert!(m.contains("no parameter list"), "{m}");
    let (_, _, m) =
        error("#declare F = function { pattern { bozo color_map { [0 rgb 0] [1 rgb 1] } } }");
    assert!(m.contains("not colours"), "{m}");
    let (_, _, m) = error("#declare F = function { pattern { scale 2 } }");
    assert!(m.contains("needs a pattern"), "{m}");
    let (_, _, m) = error(
        "#declare P = function { pigment { bozo } }\n#declare G = function { P(x, y, z) + 1 }",
    );
    assert!(m.contains("pigment or transform function"), "{m}");
    let (_, _, m) =
        error("#declare P = function { pigment { bozo } }\n#declare G = function { P(x, y, z).q }");
    assert!(m.contains("member"), "{m}");
}

#[test]
fn sky_sphere_fog_and_rainbow_declared_and_extended() {
    let s = parse(
        "#declare S = sky_sphere { pigment { rgb 1 } emission rgb 0.5 }\n\
         sky_sphere { S pigment { rgbt <0, 0, 1, 0.5> } rotate y * 90 }\n\
         #declare F = fog { fog_type 2 distance 5 fog_alt 2 turbulence 0.5 octaves 12 }\n\
         fog { F rotate z * 90 color rgbf <1, 1, 1, 0.5> }\n\
         #declare R = rainbow { angle 40 width 4 direction z }\n\
         rainbow { R jitter 0.1 arc_angle 90 }",
    );
    let Item::SkySphere(sky) = &s.items[0].value else {
        panic!("{:?}", s.items[0].value)
    };
    assert_eq!(sky.pigments.len(), 2);
    assert_eq!(sky.emission, Some([0.5, 0.5, 0.5]));
    assert_eq!(sky.transforms.len(), 1);
    let Item::Fog(fog) = &s.items[1].value else {
        panic!()
    };
    assert_eq!((fog.fog_type, fog.distance, fog.alt), (2, 5.0, 2.0));
    assert_eq!(fog.colour.0, [1.0, 1.0, 1.0, 0.5, 0.0]);
    // The up vector is turned by the rotation as it is read.
    assert!(
        (fog.up - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-12,
        "{}",
        fog.up
    );
    let turb = fog.turbulence.unwrap();
    assert_eq!((turb.amount, turb.octaves), (DVec3::splat(0.5), 10));
    let Item::Rainbow(r) = &s.items[2].value else {
        panic!()
    };
    assert_eq!((r.angle, r.width, r.jitter), (40.0, 4.0, 0.1));
    assert_eq!((r.direction, r.arc_angle), (DVec3::Z, Some(90.0)));
    // Only one of each statement made it into the scene; the declarations are not.
    assert_eq!(s.items.len(), 3);
}

#[test]
fn frame_identifiers_are_declared_before_the_scene_as_in_pov_ray() {
    let radius = |ctx: ParseContext, expr: &str| {
        let f = SourceFile::new("t.pov", format!("sphere {{ 0, {expr} }}"));
        let ast = parse_scene(&f, ctx).unwrap();
        let Item::Object(o) = &ast.items[0].value else {
            panic!("not an object")
        };
        let ShapeNode::Sphere { radius, .. } = o.shape else {
            panic!("not a sphere")
        };
        radius
    };
    let frame = crate::animation::FrameClock {
        clock: 0.25,
        clock_on: true,
        clock_delta: 0.5,
        frame_number: 7.0,
        initial_frame: 3.0,
        final_frame: 9.0,
        initial_clock: 2.0,
        final_clock: 4.0,
    };
    let ctx = ParseContext {
        frame,
        input_file_name: Some("scene.pov".into()),
        ..Default::default()
    };
    let sum = "clock + 10*clock_on + 100*clock_delta + 1000*frame_number \
               + 1e4*initial_frame + 1e5*final_frame + 1e6*initial_clock + 1e7*final_clock";
    assert_eq!(radius(ctx.clone(), sum), 42_937_060.25);
    // A still: everything 0; the identifiers exist (#ifdef) and can be declared again.
    assert_eq!(radius(ParseContext::default(), sum), 0.0);
    let f = SourceFile::new(
        "t.pov",
        "#ifdef (frame_number) #declare frame_number = 5; #end\n\
         #if (strcmp(input_file_name, \"scene.pov\") = 0) sphere { 0, frame_number } #end",
    );
    let ast = parse_scene(&f, ctx).unwrap();
    let Item::Object(o) = &ast.items[0].value else {
        panic!("not an object")
    };
    let ShapeNode::Sphere { radius, .. } = o.shape else {
        panic!("not a sphere")
    };
    assert_eq!(radius, 5.0);
}

#[test]
fn a_comma_may_end_a_vector_as_in_pov_ray() {
    assert_eq!(vector("<1, 2, 3,>"), DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(pigment_colour("rgb <0.2, 0.1, 0.5,>")[..3], [0.2, 0.1, 0.5]);
    // The first two components are needed.
    assert!(error("sphere { <1,>, 1 }").2.contains("expected"));
}

#[test]
fn an_array_element_value_is_stored_before_the_next_directive_runs() {
    // Without a `;` after `D[I]`, the `#local I = I + 1;` that follows must not run
    // while the element is read (POV-Ray reads exactly as many indices as the array has).
    let src = "#declare D = array[2] {\"a\", \"b\"}\n#declare N = array[2]\n#declare I = 0;\n\
               #while (I < 2)\n  #declare N[I] = D[I]\n  #declare I = I + 1;\n#end\n\
               #if (strcmp(N[1], \"b\") = 0) sphere { 0, 2 } #end";
    let o = sphere(src);
    let ShapeNode::Sphere { radius, .. } = o.shape else {
        panic!("not a sphere")
    };
    assert_eq!(radius, 2.0);
}
