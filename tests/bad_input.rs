//! Every bad input under `tests/bad-input/` gives the message the README's "Bad input →
//! what povrs says" table shows, so that table cannot go stale. `BLESS=1 cargo test
//! --test bad_input` rewrites the table from what povrs says now.

use std::fs;
use std::path::PathBuf;
use std::process::Command;

/// One row: what is wrong, the input file (under `tests/bad-input/`), extra arguments,
/// and whether povrs must fail (`true`) or render with a warning (`false`).
struct Case {
    what: &'static str,
    file: &'static str,
    args: &'static [&'static str],
    fails: bool,
}

const CASES: &[Case] = &[
    Case {
        what: "unclosed brace",
        file: "unclosed-brace.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "unknown keyword",
        file: "unknown-keyword.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "an object after a CSG's modifiers",
        file: "csg-non-object.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a cylinder whose ends are the same point",
        file: "degenerate-cylinder.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a plane with a zero normal",
        file: "zero-plane-normal.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "POV-Ray keyword povrs does not support",
        file: "unsupported-keyword.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "wrong argument kind (vector where float), from a `#declare`",
        file: "vector-for-float.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a vector with six components (its commas are optional, as in POV-Ray)",
        file: "vector-six-components.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "number overflow (`1e999`)",
        file: "number-overflow.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "NaN from an expression (`pow(-1, 0.5)`)",
        file: "nan.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "square root of a negative number (POV-Ray: the same error)",
        file: "sqrt-negative.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "infinity from an expression (`1e308 * 10`)",
        file: "infinity.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "several independent errors",
        file: "several-errors.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "nesting deeper than 256",
        file: "deep-nesting.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "empty file (renders the background, as POV-Ray)",
        file: "empty.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "binary garbage",
        file: "binary-garbage.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "non-UTF-8 (Latin-1) bytes in comments and strings: accepted",
        file: "latin1-in-comment.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "non-UTF-8 byte elsewhere",
        file: "latin1-outside.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "mesh index out of range",
        file: "mesh-index-out-of-range.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "count mismatch",
        file: "count-mismatch.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a surface of revolution with fewer than four points",
        file: "sor-too-few-points.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a prism whose curve does not close (rendered without it, as POV-Ray)",
        file: "prism-not-closed.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "zero-radius sphere (rendered, as POV-Ray)",
        file: "zero-radius.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "`look_at` = `location` (POV-Ray: the same parse error)",
        file: "look-at-location.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "zero-length `direction` (POV-Ray renders it silently; so does povrs, identically)",
        file: "zero-direction.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "no `#version`, no `assumed_gamma` (POV-Ray's warning)",
        file: "no-version.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "`#version 3.7` without `assumed_gamma` (POV-Ray's warning)",
        file: "no-assumed-gamma.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "zero width or height (`-W 0`)",
        file: "good.pov",
        args: &["-W", "0"],
        fails: true,
    },
    Case {
        what: "huge width and height (`-W 100000 -H 100000`)",
        file: "good.pov",
        args: &["-W", "100000", "-H", "100000"],
        fails: true,
    },
    Case {
        what: "scene file larger than `--max-file-size`",
        file: "good.pov",
        args: &["--max-file-size", "16"],
        fails: true,
    },
    Case {
        what: "unwritable output path",
        file: "good.pov",
        args: &["-o", "no/such/dir/out.png"],
        fails: true,
    },
    Case {
        what: "missing image file",
        file: "missing-image.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "missing font file",
        file: "missing-font.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "corrupt image file",
        file: "corrupt-image.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a height field whose image file is missing",
        file: "missing-height-field.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a height field's pot file of odd width",
        file: "odd-width-pot.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a polygon with fewer than three points",
        file: "polygon-too-few.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "missing include file (every folder searched is named)",
        file: "missing-include.pov",
        args: &["--no-system-includes"],
        fails: true,
    },
    Case {
        what: "syntax error inside an included file (the include chain follows)",
        file: "error-in-include.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "error inside a macro body (the call follows)",
        file: "error-in-macro.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "macro called with too few arguments",
        file: "macro-arguments.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`#end` without an opening directive",
        file: "end-without-if.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`#if` still open at the end of the file",
        file: "open-if.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "undeclared identifier",
        file: "undeclared.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "identifier of the wrong kind (a finish where a float goes)",
        file: "wrong-kind-identifier.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a file that includes itself",
        file: "include-cycle.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "array index out of range",
        file: "array-out-of-range.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "array element used before it is set",
        file: "array-unset.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "runaway macro recursion",
        file: "runaway-recursion.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`#error`",
        file: "error-directive.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a `#while` that never ends (limit lowered for the test)",
        file: "endless-while.pov",
        args: &["--max-loop-iterations", "1000"],
        fails: true,
    },
    Case {
        what: "UTF-8 byte order mark on the scene and an include (accepted; POV-Ray 3.7.0.10 accepts it on the scene only)",
        file: "bom.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "byte order mark inside a file",
        file: "bom-inside.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "UTF-16 file (POV-Ray refuses it too)",
        file: "utf16.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "function called with the wrong number of arguments",
        file: "function-arguments.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "an internal function number POV-Ray does not have",
        file: "unknown-internal.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "an ovus with a negative radius",
        file: "ovus-negative-radius.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a bicubic patch without a type",
        file: "bicubic-no-type.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a quaternion julia fractal with a function other than sqr or cube",
        file: "julia-quaternion-sin.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a julia fractal slice whose fourth component is zero",
        file: "julia-slice-t.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a spline function given a parameter list",
        file: "spline-function-params.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`fresnel` with a value other than 0 or 1",
        file: "fresnel-not-boolean.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "fewer than 2 `dispersion_samples`",
        file: "dispersion-samples.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a negative `ior` (POV-Ray renders it; so does povrs, identically)",
        file: "negative-ior.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "a polynomial term of a degree above the order",
        file: "polynomial-term.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a function height field of one point across",
        file: "height-field-grid.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a cubic sphere sweep with fewer than four spheres",
        file: "sphere-sweep-too-few.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a parametric without its second corner",
        file: "parametric-missing-corner.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "missing scene file",
        file: "missing.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a pattern modifier of another pattern (crackle's `solid` in a bozo)",
        file: "modifier-wrong-pattern.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a tiling number out of range",
        file: "tiling-number.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a pavement pattern number out of range for its tile count",
        file: "pavement-pattern-range.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a pavement with an unknown number of sides",
        file: "pavement-sides.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a pavement option in another pattern",
        file: "pavement-option-wrong-pattern.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`filter N, F` on an image without a palette (POV-Ray: \"'filter' cannot be used with non color-mapped image\")",
        file: "palette-filter-no-palette.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`transmit N, T` past the palette (POV-Ray: \"TRANSMIT color register value out of range.\")",
        file: "palette-filter-out-of-range.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "an image_map repeated zero times",
        file: "image-map-repeat-zero.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`facets` in a pigment (it is a normal pattern only)",
        file: "facets-pigment.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`warp { repeat }` along two axes",
        file: "warp-repeat-two-axes.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`average` without a `pigment_map`",
        file: "average-without-map.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a patterned texture without a `texture_map`",
        file: "texture-pattern-no-map.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a texture layered over a patterned texture",
        file: "layer-over-pattern.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a layered texture as the `#default` texture",
        file: "default-layered.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a sky_sphere without a pigment (POV-Ray: \"Empty sky_sphere statement.\")",
        file: "sky-sphere-empty.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a rainbow without a `direction`",
        file: "rainbow-zero-direction.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a rainbow whose direction is along its `up` vector",
        file: "rainbow-parallel-up.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a rainbow `arc_angle` above 360",
        file: "rainbow-arc-angle.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a rainbow `arc_angle` smaller than its `falloff_angle`",
        file: "rainbow-arc-below-falloff.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a pigment in a fog",
        file: "fog-pigment.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a fog's bare distance, unknown `fog_type`, `translate`; two sky_spheres: POV-Ray's warnings",
        file: "fog-warnings.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "the camera type after another camera item",
        file: "camera-type-not-first.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "two camera types",
        file: "camera-two-types.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`cylinder 5` camera (types are 1 to 4)",
        file: "camera-cylinder-type.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a negative camera angle",
        file: "camera-negative-angle.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a perspective camera's angle of 180",
        file: "camera-angle-180.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a spherical camera's negative vertical angle",
        file: "camera-spherical-negative-angle.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "two angles for a camera other than spherical",
        file: "camera-angle-two-numbers.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`blur_samples` minimum above its maximum",
        file: "camera-blur-samples-order.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`blur_samples 0`",
        file: "camera-blur-samples-zero.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`confidence` outside (0, 1) (POV-Ray: warning, default used)",
        file: "camera-confidence-range.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "camera vectors not perpendicular (POV-Ray: warning)",
        file: "camera-not-perpendicular.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "a mesh camera's method 2 with 2 rays per pixel",
        file: "camera-mesh-camera.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a camera item other than a transform after a declared camera",
        file: "camera-declared-then-item.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a mesh camera's distribution method 4",
        file: "camera-mesh-method.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`smooth` in a mesh camera of method 0",
        file: "camera-mesh-smooth.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`angle` in a mesh camera",
        file: "camera-mesh-angle.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`radius` on a light before `spotlight`",
        file: "light-radius-before-spotlight.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`point_at` on a point light",
        file: "light-point-at-point-light.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "an area light with zero cells along an axis",
        file: "area-light-zero-size.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "an area light of 100000×100000 lights",
        file: "area-light-too-many.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a light source in `clipped_by`",
        file: "light-in-clipped-by.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a circular area light one light wide",
        file: "area-light-circular-one-row.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "two `looks_like` in one light",
        file: "light-two-looks-like.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`orient` on a light that is not an area light",
        file: "orient-without-area-light.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "a texture on a `light_group`",
        file: "light-group-texture.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`average` without a `normal_map`",
        file: "average-normal-without-map.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a `normal_map` on a block pattern (POV-Ray: \"Keyword 'normal_map' cannot be used with this normal type.\")",
        file: "normal-map-checker.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a colour then a pigment in `checker`'s list (POV-Ray: \"No matching } in 'pigment', pigment found instead\")",
        file: "checker-colour-then-pigment.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a comparison as a declared value without parentheses (POV-Ray wants the `;` there)",
        file: "relation-in-declare.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "something other than a pigment in `bokeh`",
        file: "bokeh-unclosed.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a short list of normals after `brick` (POV-Ray 3.7.0.10 crashes)",
        file: "normal-list-short.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a missing `bump_map` file (POV-Ray: \"Cannot find image file.\")",
        file: "bump-map-missing.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a `gamma` of an image file that is not positive",
        file: "image-gamma-negative.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a missing `density_file` (POV-Ray: \"Cannot read media density file.\")",
        file: "density-file-missing.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a missing `image_pattern` file (POV-Ray: \"Cannot find image file.\")",
        file: "image-pattern-missing.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`interpolate` on a pattern other than `density_file`",
        file: "interpolate-not-density.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`slope` with a zero direction and no altitude (POV-Ray: \"Zero length for both slope and gradient.\")",
        file: "slope-zero.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "`altitude` in a `slope` with `point_at`",
        file: "slope-altitude-point-at.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a `slope` range of zero width (POV-Ray warns and ignores it)",
        file: "slope-zero-range.pov",
        args: &[],
        fails: false,
    },
    Case {
        what: "two objects in an `object` pattern",
        file: "object-pattern-two.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a `color_map` with the `object` pattern",
        file: "object-pattern-color-map.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a missing `material_map` image (POV-Ray: \"Cannot find image file.\")",
        file: "material-map-missing.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a `material_map` without textures",
        file: "material-map-no-texture.pov",
        args: &[],
        fails: true,
    },
    Case {
        what: "a pigment after a `material_map` (POV-Ray: \"No matching } in 'texture', pigment found instead\")",
        file: "material-map-then-pigment.pov",
        args: &[],
        fails: true,
    },
];

const BEGIN: &str = "<!-- bad-input table: made by tests/bad_input.rs -->";
const END: &str = "<!-- end of bad-input table -->";

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The first line povrs prints on standard error for `case`.
fn first_line(case: &Case) -> String {
    let dir = root().join("tests/bad-input");
    let out_dir = root().join("target/bad-input-out");
    fs::create_dir_all(&out_dir).unwrap();
    let out_png = out_dir.join(case.file.replace(".pov", ".png"));
    // A file left by an earlier run must not pass for this one's output.
    let _ = fs::remove_file(&out_png);
    let mut args = vec!["render", case.file, "-q"];
    if !case.args.contains(&"-W") {
        args.extend(["-W", "8", "-H", "8"]);
    }
    if !case.args.contains(&"-o") {
        args.extend(["-o", out_png.to_str().unwrap()]);
    }
    args.extend(case.args);
    let out = Command::new(env!("CARGO_BIN_EXE_povrs"))
        .args(&args)
        .current_dir(&dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(!out.status.success(), case.fails, "{}: {stderr}", case.file);
    if case.fails {
        assert!(
            !out_png.exists(),
            "{}: a failed render writes nothing",
            case.file
        );
        assert!(
            stderr.lines().count() > 1 || !located(&stderr),
            "{}: a located error shows the snippet: {stderr}",
            case.file
        );
    }
    let _ = fs::remove_file(&out_png);
    // The first line, and the include/macro chain printed under it.
    let mut lines = stderr.lines();
    let first = lines.next().unwrap_or("").to_string();
    let mut line = first.strip_prefix("povrs: ").unwrap_or(&first).to_string();
    let steps =
        lines.take_while(|l| l.starts_with("  ") && !l.trim_start().starts_with(['×', '⚠']));
    for step in steps.take(3) {
        line.push_str(" ← ");
        line.push_str(step.trim());
    }
    line
}

/// Whether a message names a line: `….pov:LINE:`.
fn located(message: &str) -> bool {
    message
        .match_indices(".pov:")
        .any(|(i, m)| message[i + m.len()..].starts_with(|c: char| c.is_ascii_digit()))
}

fn table() -> String {
    let mut t = String::from(
        "| bad input | file | what povrs says (first line; the snippet follows) |\n|---|---|---|\n",
    );
    for case in CASES {
        let msg = first_line(case);
        let file = if case.file == "missing.pov" {
            "(none)".to_string()
        } else {
            let args = if case.args.is_empty() {
                String::new()
            } else {
                format!(" `{}`", case.args.join(" "))
            };
            format!("[`{}`](tests/bad-input/{}){args}", case.file, case.file)
        };
        let msg = if msg.is_empty() {
            "(nothing: renders)".to_string()
        } else {
            format!("`` {} ``", msg.replace('|', "\\|"))
        };
        t += &format!("| {} | {file} | {msg} |\n", case.what);
    }
    t
}

#[test]
fn readme_table_matches_what_povrs_says() {
    let readme_path = root().join("README.md");
    let readme = fs::read_to_string(&readme_path).unwrap();
    let table = table();
    let (Some(b), Some(e)) = (readme.find(BEGIN), readme.find(END)) else {
        panic!("README.md has no bad-input table markers");
    };
    let current = &readme[b + BEGIN.len()..e];
    let wanted = format!("\n{table}");
    if std::env::var_os("BLESS").is_some() {
        let new = format!("{}{wanted}{}", &readme[..b + BEGIN.len()], &readme[e..]);
        fs::write(&readme_path, new).unwrap();
        return;
    }
    assert_eq!(
        current, wanted,
        "README's bad-input table is stale: run `BLESS=1 cargo test --release --test bad_input`"
    );
}
