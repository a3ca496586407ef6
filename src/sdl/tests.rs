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
            CameraItem::Perspective,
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
            FinishItem::Diffuse(0.7),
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
    let (l, c, m) = error("plane { y, 0 }");
    assert_eq!((l, c), (1, 1));
    assert!(
        m.contains("`plane` is a POV-Ray keyword that povrs does not support yet"),
        "{m}"
    );
    let (_, _, m) = error("sphere { 0, 1 pigment { checker } }");
    assert!(m.contains("`checker`"), "{m}");
    let (_, _, m) = error("#include \"colors.inc\"");
    assert!(m.contains("`#include`"), "{m}");

    // Wrong kind of value.
    let (l, c, m) = error("sphere { 0, <1,2,3> }");
    assert_eq!((l, c), (1, 13));
    assert!(m.contains("expected a float, found a vector"), "{m}");

    // Undeclared identifier.
    let (_, c, m) = error("sphere { Centre, 1 }");
    assert_eq!(c, 10);
    assert!(m.contains("undeclared identifier `Centre`"), "{m}");

    // Missing comma inside a vector.
    let (_, c, m) = error("sphere { <1 2, 3>, 1 }");
    assert_eq!(c, 13);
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

#[test]
fn independent_errors_are_reported_together_without_cascades() {
    let f = SourceFile::new(
        "m.pov",
        "sphere { 0, 1 shiny }\nsphere { <0, 1, 0>, 1 pigment { checker } }\nfoo 3;\nsphere { 0, 1 }\n",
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
