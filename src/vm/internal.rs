//! POV-Ray's built-in functions (`function { internal(N) }`, as the standard
//! `functions.inc` declares them): their names, how many parameters each takes after
//! `x, y, z` (POV-Ray's trap table), and the ones povrs evaluates.

use glam::DVec3;

use crate::scene::noise::{NoiseGenerator, noise};

/// Name and number of extra parameters of each internal function, by number.
const TABLE: &[(&str, u8)] = &[
    ("f_algbr_cyl1", 5),
    ("f_algbr_cyl2", 5),
    ("f_algbr_cyl3", 5),
    ("f_algbr_cyl4", 5),
    ("f_bicorn", 2),
    ("f_bifolia", 2),
    ("f_blob", 5),
    ("f_blob2", 4),
    ("f_boy_surface", 2),
    ("f_comma", 1),
    ("f_cross_ellipsoids", 4),
    ("f_crossed_trough", 1),
    ("f_cubic_saddle", 1),
    ("f_cushion", 1),
    ("f_devils_curve", 1),
    ("f_devils_curve_2d", 6),
    ("f_dupin_cyclid", 6),
    ("f_ellipsoid", 3),
    ("f_enneper", 1),
    ("f_flange_cover", 4),
    ("f_folium_surface", 3),
    ("f_folium_surface_2d", 6),
    ("f_glob", 1),
    ("f_heart", 1),
    ("f_helical_torus", 10),
    ("f_helix1", 7),
    ("f_helix2", 7),
    ("f_hex_x", 1),
    ("f_hex_y", 1),
    ("f_hetero_mf", 6),
    ("f_hunt_surface", 1),
    ("f_hyperbolic_torus", 3),
    ("f_isect_ellipsoids", 4),
    ("f_kampyle_of_eudoxus", 3),
    ("f_kampyle_of_eudoxus_2d", 6),
    ("f_klein_bottle", 1),
    ("f_kummer_surface_v1", 1),
    ("f_kummer_surface_v2", 4),
    ("f_lemniscate_of_gerono", 1),
    ("f_lemniscate_of_gerono_2d", 6),
    ("f_mesh1", 5),
    ("f_mitre", 1),
    ("f_nodal_cubic", 1),
    ("f_odd", 1),
    ("f_ovals_of_cassini", 4),
    ("f_paraboloid", 1),
    ("f_parabolic_torus", 3),
    ("f_ph", 0),
    ("f_pillow", 1),
    ("f_piriform", 1),
    ("f_piriform_2d", 7),
    ("f_poly4", 5),
    ("f_polytubes", 6),
    ("f_quantum", 1),
    ("f_quartic_paraboloid", 1),
    ("f_quartic_saddle", 1),
    ("f_quartic_cylinder", 3),
    ("f_r", 0),
    ("f_ridge", 6),
    ("f_ridged_mf", 6),
    ("f_rounded_box", 4),
    ("f_sphere", 1),
    ("f_spikes", 5),
    ("f_spikes_2d", 4),
    ("f_spiral", 6),
    ("f_steiners_roman", 1),
    ("f_strophoid", 4),
    ("f_strophoid_2d", 7),
    ("f_superellipsoid", 2),
    ("f_th", 0),
    ("f_torus", 2),
    ("f_torus2", 3),
    ("f_torus_gumdrop", 1),
    ("f_umbrella", 1),
    ("f_witch_of_agnesi", 2),
    ("f_witch_of_agnesi_2d", 6),
    ("f_noise3d", 0),
    ("f_pattern", 0),
    ("f_noise_generator", 1),
    ("f_pigment", 0),
    ("f_transform", 0),
];

/// The name of internal function `n`.
pub fn name(n: u16) -> Option<&'static str> {
    TABLE.get(n as usize).map(|e| e.0)
}

/// How many arguments internal function `n` takes (`x, y, z` and its extra ones).
pub fn arity(n: u16) -> Option<usize> {
    TABLE.get(n as usize).map(|e| 3 + e.1 as usize)
}

/// Evaluates internal function `n`; `args` holds `x, y, z` then the extra parameters.
/// The formulas are POV-Ray's (`fnintern.cpp`), operation for operation.
pub fn eval(n: u16, args: &[f64]) -> Result<f64, String> {
    let p = |i: usize| args.get(i).copied().unwrap_or(0.0);
    let (x, y, z) = (p(0), p(1), p(2));
    Ok(match name(n) {
        Some("f_ellipsoid") => {
            (x * x * p(3) * p(3) + y * y * p(4) * p(4) + z * z * p(5) * p(5)).sqrt()
        }
        Some("f_ph") => (x * x + z * z).sqrt().atan2(y),
        Some("f_r") => (x * x + y * y + z * z).sqrt(),
        Some("f_th") => x.atan2(z),
        Some("f_sphere") => -p(3) + (x * x + y * y + z * z).sqrt(),
        Some("f_torus") => {
            let xr = (x * x + z * z).sqrt() - p(3);
            -p(4) + (xr * xr + y * y).sqrt()
        }
        Some("f_superellipsoid") => {
            let (e, n) = (p(3), p(4));
            let pe = 2.0 / e;
            let inv_n = 1.0 / n;
            1.0 - ((x.abs().powf(pe) + y.abs().powf(pe)).powf(e * inv_n)
                + z.abs().powf(2.0 * inv_n))
            .powf(n * 0.5)
        }
        Some("f_rounded_box") => {
            let (r, bx, by, bz) = (p(3), p(4), p(5), p(6));
            let (x2, y2, z2) = (bx - r, by - r, bz - r);
            let x3 = if x < x2 { 0.0 } else { x - x2 };
            let y3 = if y < y2 { 0.0 } else { y - y2 };
            let z3 = if z < z2 { 0.0 } else { z - z2 };
            let (x2, y2, z2) = (r - bx, r - by, r - bz);
            let x = if x > x2 { 0.0 } else { x2 - x };
            let y = if y > y2 { 0.0 } else { y2 - y };
            let z = if z > z2 { 0.0 } else { z2 - z };
            -r + (x3 * x3 + y3 * y3 + z3 * z3 + x * x + y * y + z * z).sqrt()
        }
        Some("f_noise3d") => noise(DVec3::new(x, y, z), NoiseGenerator::default()),
        Some("f_noise_generator") => {
            let g = NoiseGenerator::from_number(((p(3) as i32) & 3) as i64).unwrap_or_default();
            noise(DVec3::new(x, y, z), g)
        }
        Some(other) => {
            return Err(format!(
                "the internal function {other} (internal({n})) is a POV-Ray feature that povrs does not support yet"
            ));
        }
        None => return Err(format!("there is no internal function {n}")),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_matches_functions_inc_numbering() {
        assert_eq!(name(0), Some("f_algbr_cyl1"));
        assert_eq!(name(61), Some("f_sphere"));
        assert_eq!(name(76), Some("f_noise3d"));
        assert_eq!(arity(70), Some(5));
    }

    #[test]
    fn simple_shapes() {
        assert_eq!(eval(61, &[3.0, 4.0, 0.0, 1.0]).unwrap(), 4.0);
        assert_eq!(eval(57, &[3.0, 4.0, 0.0]).unwrap(), 5.0);
        // A torus of radii 2 and 0.5: the tube's surface at x = 2.5.
        assert!(eval(70, &[2.5, 0.0, 0.0, 2.0, 0.5]).unwrap().abs() < 1e-12);
        assert!(
            eval(0, &[0.0; 8])
                .unwrap_err()
                .contains("does not support yet")
        );
    }
}
