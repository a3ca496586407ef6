//! `height_field { "file" [smooth] [water_level W] }` (POV-Ray `hfield.cpp`): a grid of
//! 16-bit heights, each cell split into two triangles, in the unit box `<0,0,0>`–`<1,1,1>`
//! of its own space; rays walk a grid of blocks and then the cells of each block by a DDA.

use glam::DVec3;

use super::{Bounds, BoxShape, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::image_map::gif_indices;
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// POV-Ray's `HFIELD_OFFSET`: the margin of the height bounds.
const HFIELD_OFFSET: f64 = 0.001;
/// POV-Ray's `HFIELD_TOLERANCE`: the least distance of a traversal's start.
const HFIELD_TOLERANCE: f64 = 1e-6;
/// POV-Ray's `BOUND_HUGE`.
const BOUND_HUGE: f64 = 2.0e10;

/// One block of cells and its height range (POV-Ray `HFIELD_BLOCK`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Block {
    xmin: i64,
    xmax: i64,
    zmin: i64,
    zmax: i64,
    ymin: f64,
    ymax: f64,
}

/// A height field.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightField {
    /// Heights, `width × depth`, row `z` (0 = the image's bottom row) after row.
    map: Vec<u16>,
    /// Grid points along x (the image width).
    width: usize,
    /// Grid points along z (the image height).
    depth: usize,
    /// Per-point normals for `smooth` (POV-Ray keeps them as `short`s).
    normals: Option<Vec<[i16; 3]>>,
    /// Lower corner of the bounds in grid space (y: the water level or lowest height).
    corner1: DVec3,
    /// Upper corner of the bounds in grid space.
    corner2: DVec3,
    /// Lowest and highest heights.
    min_y: f64,
    max_y: f64,
    /// The blocks, `block_nx × block_nz`.
    blocks: Vec<Block>,
    block_nx: i64,
    block_nz: i64,
    block_wx: i64,
    block_wz: i64,
    /// Grid space → world.
    pub transform: Transform,
}

/// A cell's triangles' height interval test, then the two triangle tests.
struct Walk<'a> {
    hf: &'a HeightField,
    origin: DVec3,
    dir: DVec3,
    mindist: f64,
    maxdist: f64,
    /// Stop at the first cell with a hit (an object outside any CSG).
    first_only: bool,
    hit: &'a mut dyn FnMut(f64, u32),
}

impl HeightField {
    /// The height field of `heights` (`width × depth`, row 0 the bottom of the image),
    /// `smooth` and with water level `water` (POV-Ray `Parse_HField`, `Compute_HField`):
    /// the grid is scaled to the unit box; with `hierarchy` the cells are grouped in
    /// about √n × √n blocks (`build_hfield_blocks`).
    pub fn new(
        heights: Vec<u16>,
        width: usize,
        depth: usize,
        smooth: bool,
        water: f64,
        hierarchy: bool,
    ) -> HeightField {
        let scale = DVec3::new(
            1.0 / (width as f64 - 1.0),
            1.0 / 65536.0,
            1.0 / (depth as f64 - 1.0),
        );
        let transform = Transform::from_op(&TransformOp::Scale(scale));
        let min_y = heights.iter().copied().min().unwrap_or(0) as f64;
        let max_y = heights.iter().copied().max().unwrap_or(0) as f64;
        let corner1 = DVec3::new(0.0, min_y.max(65536.0 * water) - HFIELD_OFFSET, 0.0);
        let corner2 = DVec3::new(
            width as f64 - 1.0,
            max_y + HFIELD_OFFSET,
            depth as f64 - 1.0,
        );
        let mut hf = HeightField {
            map: heights,
            width,
            depth,
            normals: None,
            corner1,
            corner2,
            min_y,
            max_y,
            blocks: Vec::new(),
            block_nx: 1,
            block_nz: 1,
            block_wx: 0,
            block_wz: 0,
            transform,
        };
        if smooth {
            hf.normals = Some(hf.smooth_normals());
        }
        hf.build_blocks(hierarchy);
        hf
    }

    /// Highest cell index along x (`Data->max_x`).
    fn max_x(&self) -> i64 {
        self.width as i64 - 2
    }

    /// Highest cell index along z (`Data->max_z`).
    fn max_z(&self) -> i64 {
        self.depth as i64 - 2
    }

    /// The height at grid point (`x`, `z`) (POV-Ray `Get_Height`).
    #[inline]
    fn height(&self, x: i64, z: i64) -> f64 {
        self.map[z as usize * self.width + x as usize] as f64
    }

    /// The unit normal at each grid point: the sum of the up-facing unit normals of the
    /// four triangles around it that lie inside the grid, normalised and stored as
    /// `(short)(32767 · n)` (POV-Ray `smooth_height_field`, `add_single_normal`).
    fn smooth_normals(&self) -> Vec<[i16; 3]> {
        let (xs, zs) = (self.width as i64 - 1, self.depth as i64 - 1);
        let point = |x: i64, z: i64| DVec3::new(x as f64, self.height(x, z), z as f64);
        let mut out = Vec::with_capacity(self.width * self.depth);
        for i in 0..=zs {
            for j in 0..=xs {
                let mut n = DVec3::ZERO;
                let tris = [
                    (j + 1, i, j, i + 1),
                    (j, i + 1, j - 1, i),
                    (j - 1, i, j, i - 1),
                    (j, i - 1, j + 1, i),
                ];
                for (x1, z1, x2, z2) in tris {
                    if x1 < 0
                        || z1 < 0
                        || x2 < 0
                        || z2 < 0
                        || x1 > xs
                        || z1 > zs
                        || x2 > xs
                        || z2 > zs
                    {
                        continue;
                    }
                    let v0 = point(j, i);
                    let t0 = point(x2, z2) - v0;
                    let t1 = point(x1, z1) - v0;
                    let mut nt = safe_normalize(t0.cross(t1));
                    if nt.y < 0.0 {
                        nt *= -1.0;
                    }
                    n += nt;
                }
                let n = safe_normalize(n);
                out.push([
                    (32767.0 * n.x) as i16,
                    (32767.0 * n.y) as i16,
                    (32767.0 * n.z) as i16,
                ]);
            }
        }
        out
    }

    /// POV-Ray `build_hfield_blocks`: one block without `hierarchy` (or when one would do),
    /// else `⌊√max_x⌋ × ⌊√max_z⌋` blocks (one more where they fall short), each with its
    /// height range, its lower end raised to the water level.
    fn build_blocks(&mut self, hierarchy: bool) {
        let (max_x, max_z) = (self.max_x(), self.max_z());
        let mut nx = ((max_x as f64).sqrt() as i64).max(1);
        let mut nz = ((max_z as f64).sqrt() as i64).max(1);
        let wx = ((max_x + 2) as f64 / nx as f64).ceil() as i64;
        let wz = ((max_z + 2) as f64 / nz as f64).ceil() as i64;
        if nx * wx < max_x + 2 {
            nx += 1;
        }
        if nz * wz < max_z + 2 {
            nz += 1;
        }
        if !hierarchy || (nx == 1 && nz == 1) {
            self.blocks = vec![Block {
                xmin: 0,
                xmax: max_x,
                zmin: 0,
                zmax: max_z,
                ymin: self.corner1.y,
                ymax: self.corner2.y,
            }];
            self.block_nx = 1;
            self.block_nz = 1;
            self.block_wx = max_x + 2;
            self.block_wz = self.max_y as i64 + 2;
            return;
        }
        let water = self.corner1.y;
        let mut blocks = Vec::with_capacity((nx * nz) as usize);
        for z in 0..nz {
            for x in 0..nx {
                let (xmin, zmin) = (x * wx, z * wz);
                let xmax = ((x + 1) * wx - 1).min(max_x);
                let zmax = ((z + 1) * wz - 1).min(max_z);
                let (mut ymin, mut ymax) = (BOUND_HUGE, -BOUND_HUGE);
                for i in xmin..=xmax + 1 {
                    for j in zmin..=zmax + 1 {
                        let y = self.height(i, j);
                        ymin = ymin.min(y);
                        ymax = ymax.max(y);
                    }
                }
                blocks.push(Block {
                    xmin,
                    xmax,
                    zmin,
                    zmax,
                    ymin: ymin.max(water) - HFIELD_OFFSET,
                    ymax: ymax + HFIELD_OFFSET,
                });
            }
        }
        self.blocks = blocks;
        self.block_nx = nx;
        self.block_nz = nz;
        self.block_wx = wx;
        self.block_wz = wz;
    }

    /// The grid-space normal of triangle `tri` (0 lower, 1 upper) of cell (`x`, `z`), as
    /// `intersect_pixel` sets it up.
    fn cell_normal(&self, x: i64, z: i64, tri: u32) -> DVec3 {
        let y1 = self.height(x, z);
        let y2 = self.height(x + 1, z);
        let y3 = self.height(x, z + 1);
        let y4 = self.height(x + 1, z + 1);
        if tri == 0 {
            DVec3::new(y1 - y2, 1.0, y1 - y3)
        } else {
            DVec3::new(y3 - y4, 1.0, y2 - y4)
        }
    }

    /// The walk from the bounding box entry (POV-Ray `HField::All_Intersections`).
    fn walk(&self, ray: &Ray, first_only: bool, hit: &mut dyn FnMut(f64, u32)) {
        let (origin, dir) = super::local_ray(&self.transform, ray);
        let local = Ray {
            origin,
            direction: dir,
        };
        let Some((mut depth1, _, depth2, _)) =
            BoxShape::new(self.corner1, self.corner2).slabs(&local)
        else {
            return;
        };
        if depth1 < HFIELD_TOLERANCE {
            depth1 = HFIELD_TOLERANCE;
            if depth1 > depth2 {
                return;
            }
        }
        let start = origin + depth1 * dir;
        let mut w = Walk {
            hf: self,
            origin,
            dir,
            mindist: depth1,
            maxdist: depth2,
            first_only,
            hit,
        };
        w.blocks(start);
    }
}

/// POV-Ray `HField::normalize`: `v / |v|`, or `<0, 1, 0>` for a length within `EPSILON`.
fn safe_normalize(v: DVec3) -> DVec3 {
    let len = v.length();
    if len.abs() > EPSILON {
        v * (1.0 / len)
    } else {
        DVec3::Y
    }
}

/// POV-Ray's `sign`: `1` for `x ≥ 0`, else `−1`.
fn sign(x: f64) -> i64 {
    if x >= 0.0 { 1 } else { -1 }
}

impl Walk<'_> {
    /// POV-Ray `intersect_pixel`: the cell's two triangles if their heights overlap
    /// `[h1, h2]`; a hit is a plane distance in `[mindist, maxdist]` whose point lies in
    /// the triangle within `10⁻⁴`. Returns whether anything was reported.
    fn pixel(&mut self, x: i64, z: i64, h1: f64, h2: f64) -> bool {
        let hf = self.hf;
        let z = z.min(hf.max_z());
        let x = x.min(hf.max_x());
        let y1 = hf.height(x, z);
        let y2 = hf.height(x + 1, z);
        let y3 = hf.height(x, z + 1);
        let y4 = hf.height(x + 1, z + 1);
        let (min23, max23) = if y2 < y3 { (y2, y3) } else { (y3, y2) };
        if y1.min(y4).min(min23) > h2 || y1.max(y4).max(max23) < h1 {
            return false;
        }
        let cell = (z as u32 * hf.width as u32 + x as u32) * 2;
        let (o, d) = (self.origin, self.dir);
        let mut found = false;
        if y1.max(max23) >= h1 && y1.min(min23) <= h2 {
            let p = DVec3::new(x as f64, y1, z as f64);
            let n = DVec3::new(y1 - y2, 1.0, y1 - y3);
            let dot = n.dot(d);
            if !(-EPSILON..=EPSILON).contains(&dot) {
                let t = n.dot(p - o) / dot;
                if t >= self.mindist && t <= self.maxdist {
                    let s = o.x + t * d.x - x as f64;
                    let u = o.z + t * d.z - z as f64;
                    if s >= -0.0001 && u >= -0.0001 && s + u <= 1.0001 {
                        (self.hit)(t, cell);
                        found = true;
                    }
                }
            }
        }
        if y4.max(max23) >= h1 && y4.min(min23) <= h2 {
            let p = DVec3::new((x + 1) as f64, y4, (z + 1) as f64);
            let n = DVec3::new(y3 - y4, 1.0, y2 - y4);
            let dot = n.dot(d);
            if !(-EPSILON..=EPSILON).contains(&dot) {
                let t = n.dot(p - o) / dot;
                if t >= self.mindist && t <= self.maxdist {
                    let s = o.x + t * d.x - x as f64;
                    let u = o.z + t * d.z - z as f64;
                    if s <= 1.0001 && u <= 1.0001 && s + u >= 0.9999 {
                        (self.hit)(t, cell + 1);
                        found = true;
                    }
                }
            }
        }
        found
    }

    /// POV-Ray `dda_traversal`: the cells of `block` along the ray from `start`, stepping
    /// on the driving axis and on the other when the error term passes zero; whether
    /// anything was reported.
    fn dda(&mut self, start: DVec3, block: Block) -> bool {
        let hf = self.hf;
        let mut found = false;
        let (mut px, mut pz) = (start.x, start.z);
        let xmin = block.xmin;
        let xmax = (block.xmax + 1).min(hf.max_x());
        let zmin = block.zmin;
        let zmax = (block.zmax + 1).min(hf.max_z());
        let ymin = start.y.min(block.ymin) - EPSILON;
        let ymax = start.y.max(block.ymax) + EPSILON;
        if px < xmin as f64 {
            if px < xmin as f64 - HFIELD_OFFSET {
                return false;
            }
            px = xmin as f64;
        } else if px > xmax as f64 + 1.0 - EPSILON {
            if px > xmax as f64 + 1.0 + EPSILON {
                return false;
            }
            px = xmax as f64 + 1.0 - EPSILON;
        }
        if pz < zmin as f64 {
            if pz < zmin as f64 - HFIELD_OFFSET {
                return false;
            }
            pz = zmin as f64;
        } else if pz > zmax as f64 + 1.0 - EPSILON {
            if pz > zmax as f64 + 1.0 + EPSILON {
                return false;
            }
            pz = zmax as f64 + 1.0 - EPSILON;
        }
        let (dx, dy, dz) = (self.dir.x, self.dir.y, self.dir.z);
        // The driving axis `a` (x, or z when |dz| > |dx|) and the other `b`.
        let x_drives = dx.abs() >= dz.abs();
        let (da, db, pa, pb) = if x_drives {
            (dx, dz, px, pz)
        } else {
            (dz, dx, pz, px)
        };
        let (amin, amax, bmin, bmax) = if x_drives {
            (xmin, xmax, zmin, zmax)
        } else {
            (zmin, zmax, xmin, xmax)
        };
        let delta = (db / da).abs();
        let mut a = pa as i64;
        let mut b = pb as i64;
        let a0 = pa - pa.floor();
        let b0 = pb - pb.floor();
        let (sa, sb) = (sign(da), sign(db));
        let mut error = if da >= 0.0 {
            if db >= 0.0 {
                b0 + delta * (1.0 - a0) - 1.0
            } else {
                -(b0 - delta * (1.0 - a0))
            }
        } else if db >= 0.0 {
            b0 + delta * a0 - 1.0
        } else {
            -(b0 - delta * a0)
        };
        let deltay = dy / da.abs();
        let mut neary = if da >= 0.0 {
            start.y - a0 * deltay
        } else {
            start.y - (1.0 - a0) * deltay
        };
        let mut fary = neary + deltay;
        // The z-driven loop tests its height range with an extra `EPSILON`.
        let slack = if x_drives { 0.0 } else { EPSILON };
        let cell = |a: i64, b: i64| if x_drives { (a, b) } else { (b, a) };
        loop {
            let (y1, y2) = if neary < fary {
                (neary, fary)
            } else {
                (fary, neary)
            };
            let (x, z) = cell(a, b);
            if self.pixel(x, z, y1, y2) {
                if self.first_only {
                    return true;
                }
                found = true;
            }
            if error > EPSILON {
                b += sb;
                if b < bmin || b > bmax {
                    break;
                }
                let (x, z) = cell(a, b);
                if self.pixel(x, z, y1, y2) {
                    if self.first_only {
                        return true;
                    }
                    found = true;
                }
                error -= 1.0;
            } else if error > -EPSILON {
                b += sb;
                error -= 1.0;
            }
            a += sa;
            error += delta;
            neary = fary;
            fary += deltay;
            if !(neary >= ymin - slack
                && neary <= ymax + slack
                && a >= amin
                && a <= amax
                && b >= bmin
                && b <= bmax)
            {
                break;
            }
        }
        found
    }

    /// POV-Ray `block_traversal`: a ray straight up or down tests one cell; one block is
    /// walked by [`Walk::dda`]; otherwise the blocks along the ray, each whose height
    /// range the ray's crosses.
    fn blocks(&mut self, start: DVec3) -> bool {
        let hf = self.hf;
        let (dx, dy, dz) = (self.dir.x, self.dir.y, self.dir.z);
        let maxdv = if dx > dz { dx } else { dz };
        if dx.abs() < EPSILON && dz.abs() < EPSILON {
            let neary = start.y;
            let fary = if dy >= 0.0 { 65536.0 } else { 0.0 };
            return self.pixel(
                start.x as i64,
                start.z as i64,
                neary.min(fary),
                neary.max(fary),
            );
        }
        if hf.block_nx <= 1 && hf.block_nz <= 1 {
            return self.dda(start, hf.blocks[0]);
        }
        let (xmax, zmax) = (hf.block_nx, hf.block_nz);
        let ymin = hf.min_y - EPSILON;
        let ymax = hf.max_y + EPSILON;
        let dx_zero = dx.abs() < EPSILON;
        let dz_zero = dz.abs() < EPSILON;
        let (signx, signz) = (sign(dx), sign(dz));
        let mut x = (start.x / hf.block_wx as f64) as i64;
        let mut z = (start.z / hf.block_wz as f64) as i64;
        let mut near_p = start;
        let mut neary = start.y;
        let mut found = false;
        loop {
            let block = hf.blocks[(z * hf.block_nx + x) as usize];
            let k1 = if dx_zero {
                BOUND_HUGE
            } else if signx >= 0 {
                (block.xmax as f64 + 1.0 - self.origin.x) / dx
            } else {
                (block.xmin as f64 - self.origin.x) / dx
            };
            let k2 = if dz_zero {
                BOUND_HUGE
            } else if signz >= 0 {
                (block.zmax as f64 + 1.0 - self.origin.z) / dz
            } else {
                (block.zmin as f64 - self.origin.z) / dz
            };
            let (dist, nx, nz) = if dz_zero || (!dx_zero && k1 < k2 - EPSILON / maxdv && k1 > 0.0) {
                (k1, x + signx, z)
            } else if dz_zero || (!dx_zero && k1 < k2 + EPSILON / maxdv && k1 > 0.0) {
                (k1, x + signx, z + signz)
            } else {
                (k2, x, z + signz)
            };
            let far_p = self.origin + dist * self.dir;
            let fary = far_p.y;
            let (y1, y2) = if neary < fary {
                (neary, fary)
            } else {
                (fary, neary)
            };
            if y1 <= block.ymax + EPSILON && y2 >= block.ymin - EPSILON && self.dda(near_p, block) {
                if self.first_only {
                    return true;
                }
                found = true;
            }
            x = nx;
            z = nz;
            near_p = far_p;
            neary = fary;
            if !(x >= 0 && x < xmax && z >= 0 && z < zmax && neary >= ymin && neary <= ymax) {
                break;
            }
        }
        found
    }
}

/// The heights of a Fractint continuous-potential file (`pot`): a GIF twice as wide as
/// the field, whose left half holds each height's high byte as a palette index and whose
/// right half the low byte, the palette itself unused (POV-Ray's `Gif::Read` with
/// `IsPOTFile`, which makes a 16-bit grey image of them; `image_height_at` reads that
/// as any 16-bit grey image).
fn decode_pot(bytes: &[u8]) -> Result<(Vec<u16>, usize, usize), String> {
    let (indices, w, h, _) = gif_indices(bytes)?;
    if w % 2 != 0 {
        return Err("Invalid width for POT file".into());
    }
    let half = w / 2;
    let heights = indices
        .chunks_exact(w)
        .flat_map(|row| {
            let (high, low) = row.split_at(half);
            high.iter()
                .zip(low)
                .map(|(&hi, &lo)| grey16(u16::from(hi) << 8 | u16::from(lo)))
        })
        .collect();
    Ok((heights, half, h))
}

/// The 16-bit heights of an image file by POV-Ray's rule (`image_height_at`): a palette
/// image gives `index · 256`; a grey image `(u16)(grey · 65535)` of its `f32` grey value;
/// a colour image of more than 8 bits its weighted grey (`0.297 r + 0.589 g + 0.114 b`)
/// likewise; an 8-bit colour image `(r · 256 + g) · 255` (red the high byte, green the
/// low); a `pot` file as a 16-bit grey image ([`decode_pot`]). Returns the heights,
/// bottom row first, with the width and height.
pub fn decode_heights(bytes: &[u8], format: &str) -> Result<(Vec<u16>, usize, usize), String> {
    let (rows, w, h): (Vec<u16>, usize, usize) = match format {
        "gif" => {
            let (indices, w, h, _) = gif_indices(bytes)?;
            (indices.iter().map(|&i| i as u16 * 256).collect(), w, h)
        }
        "pot" => decode_pot(bytes)?,
        "png" => decode_png(bytes)?,
        _ => {
            let fmt = match format {
                "tga" => image::ImageFormat::Tga,
                "jpeg" => image::ImageFormat::Jpeg,
                "ppm" | "pgm" => image::ImageFormat::Pnm,
                _ => image::guess_format(bytes).map_err(|e| e.to_string())?,
            };
            let img = image::load_from_memory_with_format(bytes, fmt).map_err(|e| e.to_string())?;
            let (w, h) = (img.width() as usize, img.height() as usize);
            let c = img.color();
            let sixteen = c.bytes_per_pixel() / c.channel_count() > 1;
            let v: Vec<u16> = match (c.has_color(), sixteen) {
                (false, false) => img.to_luma8().pixels().map(|p| grey8(p.0[0])).collect(),
                (false, true) => img.to_luma16().pixels().map(|p| grey16(p.0[0])).collect(),
                (true, false) => img
                    .to_rgb8()
                    .pixels()
                    .map(|p| rgb8(p.0[0], p.0[1]))
                    .collect(),
                (true, true) => img.to_rgb16().pixels().map(|p| rgb16(p.0)).collect(),
            };
            (v, w, h)
        }
    };
    if w < 2 || h < 2 {
        return Err("a height field needs an image of at least 2 × 2 pixels".into());
    }
    let mut out = Vec::with_capacity(w * h);
    for z in 0..h {
        out.extend_from_slice(&rows[(h - 1 - z) * w..(h - z) * w]);
    }
    Ok((out, w, h))
}

/// The heights of `height_field { function W, H { … } }`, in the order
/// [`decode_heights`] gives them: POV-Ray samples the function into a 16-bit grey image
/// (`Make_Pattern_Image`), the pixel in column `i`, row `j` being `f(i/(W−1), j/(H−1))`,
/// and reads it back as any grey image; the image's row 0 is the far edge (grid row
/// `H−1`).
pub fn function_heights(
    width: usize,
    height: usize,
    mut f: impl FnMut(f64, f64) -> Result<f64, String>,
) -> Result<Vec<u16>, String> {
    sample_grid(width, height, |x, y| {
        Ok(grey16(grey16_store(f(x, y)? as f32)))
    })
}

/// The heights `h(x, y)` of a `width × height` image sampled at `(i/(W−1), j/(H−1))`,
/// in the order of [`decode_heights`] (image row 0, `j = 0`, is the far edge).
fn sample_grid(
    width: usize,
    height: usize,
    mut h: impl FnMut(f64, f64) -> Result<u16, String>,
) -> Result<Vec<u16>, String> {
    let mut out = vec![0; width * height];
    for j in 0..height {
        let y = j as f64 / (height as f64 - 1.0);
        let row = &mut out[(height - 1 - j) * width..(height - j) * width];
        for (i, cell) in row.iter_mut().enumerate() {
            *cell = h(i as f64 / (width as f64 - 1.0), y)?;
        }
    }
    Ok(out)
}

/// The heights of `height_field { function W, H { pigment { … } } }`, in the order of
/// [`function_heights`]: POV-Ray samples the pigment into a 16-bit colour image without
/// premultiplied alpha (`Make_Pattern_Image`), each channel stored as
/// `unsigned short(c · 65535f)` as [`grey16_store`] does, and reads it back as a colour
/// image of more than 8 bits, by its weighted grey.
pub fn function_colour_heights(
    width: usize,
    height: usize,
    mut f: impl FnMut(f64, f64) -> Result<[f64; 3], String>,
) -> Result<Vec<u16>, String> {
    sample_grid(width, height, |x, y| {
        Ok(rgb16(f(x, y)?.map(|v| grey16_store(v as f32))))
    })
}

/// A grey value stored in a 16-bit grey image as POV-Ray's `GrayImage::SetGrayValue`
/// does, `unsigned short(gray * 65535.0f)` with no clipping: on x86-64 the float goes to
/// a 32-bit integer by truncation (the "integer indefinite" `i32::MIN` when it is out of
/// range or NaN) whose low 16 bits are kept, so values past 0…1 wrap around.
fn grey16_store(gray: f32) -> u16 {
    let v = gray * 65535.0;
    let i = if v.is_finite() && v > -2147483649.0 && v < 2147483648.0 {
        v as i32
    } else {
        i32::MIN
    };
    i as u16
}

/// A PNG's heights, palette images by index (the `png` crate without expansion), as
/// POV-Ray's PNG reader stores them (`png.cpp` `Read`).
fn decode_png(bytes: &[u8]) -> Result<(Vec<u16>, usize, usize), String> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
    let mut buf = vec![
        0;
        reader
            .output_buffer_size()
            .ok_or("the image is too large")?
    ];
    let info = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    let (w, h) = (info.width as usize, info.height as usize);
    let bits = info.bit_depth as usize;
    let channels = info.color_type.samples();
    let line = info.line_size;
    let sample = |row: &[u8], i: usize| -> u16 {
        match bits {
            16 => u16::from_be_bytes([row[2 * i], row[2 * i + 1]]),
            8 => row[i] as u16,
            b => {
                let per = 8 / b;
                let byte = row[i / per];
                let shift = 8 - b * (i % per + 1);
                ((byte >> shift) & ((1 << b) - 1) as u8) as u16
            }
        }
    };
    // Grey of up to 8 bits goes through a grey colour table: each level `v / max` as
    // red, green and blue, stored back as `(u8)(grey · 255)` of their weighted grey.
    let table_grey = |v: u16| -> u8 {
        let f = v as f32 / ((1u32 << bits) - 1) as f32;
        ((f * 0.297 + f * 0.589 + f * 0.114) * 255.0) as u8
    };
    let mut out = Vec::with_capacity(w * h);
    for y in 0..h {
        let row = &buf[y * line..(y + 1) * line];
        for x in 0..w {
            let s = |c: usize| sample(row, x * channels + c);
            out.push(match info.color_type {
                png::ColorType::Indexed => s(0) * 256,
                png::ColorType::Grayscale if bits <= 8 => grey8(table_grey(s(0))),
                png::ColorType::Grayscale | png::ColorType::GrayscaleAlpha => match bits {
                    16 => grey16(s(0)),
                    _ => grey8(s(0) as u8),
                },
                png::ColorType::Rgb | png::ColorType::Rgba => {
                    if bits == 16 {
                        rgb16([s(0), s(1), s(2)])
                    } else {
                        rgb8(s(0) as u8, s(1) as u8)
                    }
                }
            });
        }
    }
    Ok((out, w, h))
}

/// An 8-bit grey level as a height: `(u16)((v / 255f) · 65535f)` in `f32`.
fn grey8(v: u8) -> u16 {
    (v as f32 / 255.0 * 65535.0) as u16
}

/// A 16-bit grey level as a height, in `f32` as [`grey8`].
fn grey16(v: u16) -> u16 {
    (v as f32 / 65535.0 * 65535.0) as u16
}

/// An 8-bit colour as a height: red the high byte, green the low.
fn rgb8(r: u8, g: u8) -> u16 {
    let (r, g) = ((r as f32 / 255.0) as f64, (g as f32 / 255.0) as f64);
    ((r * 256.0 + g) * 255.0) as u16
}

/// A 16-bit colour as a height: its weighted grey (POV-Ray's `GREY_SCALE3`).
fn rgb16(c: [u16; 3]) -> u16 {
    let [r, g, b] = c.map(|v| (v as f32 / 65535.0) as f64);
    ((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0) as u16
}

impl Geometry for HeightField {
    /// Every hit along the ray (POV-Ray's walk for an object inside a CSG).
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        self.walk(ray, false, hit);
    }

    /// The hits of the first cell that has any (POV-Ray stops there for an object
    /// outside a CSG), of which the nearest in `(t_min, limit)`, the last of equals.
    fn nearest(&self, ray: &Ray, t_min: f64, limit: f64) -> Option<(f64, u32)> {
        let mut best: Option<(f64, u32)> = None;
        self.walk(ray, true, &mut |t, sub| {
            if t > t_min && t < limit && best.is_none_or(|(b, _)| t <= b) {
                best = Some((t, sub));
            }
        });
        best
    }

    /// Outside the grid or above its top: outside; below the water level: inside; else
    /// below the plane of the triangle over the point, heights raised to the water
    /// (POV-Ray `HField::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        let t = self.transform.inverse_point(p);
        let water = self.corner1.y;
        if t.x < 0.0 || t.x >= self.corner2.x || t.z < 0.0 || t.z >= self.corner2.z {
            return false;
        }
        if t.y >= self.corner2.y {
            return false;
        }
        if t.y < water {
            return true;
        }
        let h = |x: i64, z: i64| self.height(x, z).max(water);
        let (mut px, mut pz) = (t.x as i64, t.z as i64);
        let (x, z) = (t.x - px as f64, t.z - pz as f64);
        let (origin, n) = if x + z < 1.0 {
            let (y1, y2, y3) = (h(px, pz), h(px + 1, pz), h(px, pz + 1));
            (
                DVec3::new(px as f64, y1, pz as f64),
                DVec3::new(y1 - y2, 1.0, y1 - y3),
            )
        } else {
            px = t.x.ceil() as i64;
            pz = t.z.ceil() as i64;
            let (y1, y2, y3) = (h(px, pz), h(px - 1, pz), h(px, pz - 1));
            (
                DVec3::new(px as f64, y1, pz as f64),
                DVec3::new(y2 - y1, 1.0, y3 - y1),
            )
        };
        t.dot(n) < origin.dot(n)
    }

    /// Flat: the hit triangle's normal; `smooth`: the four corner normals of the cell,
    /// each taken to world space and normalised, blended bilinearly (POV-Ray
    /// `HField::Normal`).
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let Some(normals) = &self.normals else {
            let cell = (sub / 2) as usize;
            let (x, z) = ((cell % self.width) as i64, (cell / self.width) as i64);
            return self
                .transform
                .normal(self.cell_normal(x, z, sub & 1))
                .normalize();
        };
        let l = self.transform.inverse_point(p);
        let px = (l.x as i64).min(self.max_x());
        let pz = (l.z as i64).min(self.max_z());
        let x = l.x - px as f64;
        let z = l.z - pz as f64;
        let n = |i: i64, j: i64| {
            let s = normals[j as usize * self.width + i as usize];
            self.transform
                .normal(DVec3::new(s[0] as f64, s[1] as f64, s[2] as f64))
                .normalize()
        };
        let (n0, n1, n2, n3) = (n(px, pz), n(px + 1, pz), n(px, pz + 1), n(px + 1, pz + 1));
        let u = 1.0 - x;
        let v = 1.0 - z;
        let r = DVec3::new(
            v * (u * n0.x + x * n1.x) + z * (u * n2.x + x * n3.x),
            v * (u * n0.y + x * n1.y) + z * (u * n2.y + x * n3.y),
            v * (u * n0.z + x * n1.z) + z * (u * n2.z + x * n3.z),
        );
        r.normalize()
    }

    /// The grid's box between the corners under the transform (POV-Ray
    /// `HField::Compute_BBox`).
    fn bounds(&self) -> Option<Bounds> {
        Some(self.transform.bounds(self.corner1, self.corner2))
    }

    /// Every transform composes (POV-Ray `HField::Transform`).
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        self.transform = self.transform.then(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pyramid(smooth: bool, hierarchy: bool) -> HeightField {
        let n = 9;
        let mut h = Vec::new();
        for z in 0..n {
            for x in 0..n {
                let d = (x as i64 - 4).abs().max((z as i64 - 4).abs());
                h.push((65535 - d * 16000) as u16);
            }
        }
        HeightField::new(h, n, n, smooth, 0.0, hierarchy)
    }

    #[test]
    fn a_pot_file_joins_high_and_low_bytes_and_refuses_an_odd_width() {
        let bytes = std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenes/shapes/hf/crater.pot"
        ))
        .unwrap();
        let (heights, w, h) = decode_heights(&bytes, "pot").unwrap();
        assert_eq!((w, h), (40, 30));
        let (indices, gw, _, _) = gif_indices(&bytes).unwrap();
        assert_eq!(gw, 80);
        // Grid row 0 is the file's last row.
        let row = &indices[29 * 80..30 * 80];
        for x in 0..40 {
            assert_eq!(heights[x], u16::from(row[x]) << 8 | u16::from(row[40 + x]));
        }
        assert!(heights.iter().any(|v| v & 0xFF != 0));
        let mut odd = Vec::new();
        {
            let mut e = gif::Encoder::new(&mut odd, 3, 2, &[0; 768]).unwrap();
            e.write_frame(&gif::Frame::from_indexed_pixels(3, 2, vec![0; 6], None))
                .unwrap();
        }
        let err = decode_heights(&odd, "pot").unwrap_err();
        assert!(err.contains("Invalid width"), "{err}");
    }

    #[test]
    fn a_ray_from_above_hits_the_top() {
        for (smooth, hierarchy) in [(false, false), (true, true)] {
            let hf = pyramid(smooth, hierarchy);
            let r = Ray::new(DVec3::new(0.5, 5.0, 0.5), DVec3::NEG_Y);
            let (t, sub) = hf.nearest(&r, 1e-4, f64::INFINITY).expect("hit");
            assert!((t - (5.0 - 65535.0 / 65536.0)).abs() < 1e-6, "{t}");
            let n = hf.normal(r.origin + t * r.direction, sub);
            assert!(n.y > 0.3, "{n}");
        }
    }

    #[test]
    fn slanting_rays_agree_with_and_without_blocks() {
        let (a, b) = (pyramid(false, false), pyramid(false, true));
        for i in 0..50 {
            let f = i as f64 / 50.0;
            let r = Ray::new(
                DVec3::new(-1.0, 1.5, f),
                DVec3::new(1.0, -0.9 + f * 0.5, 0.3 * f).normalize(),
            );
            let ha = a.nearest(&r, 1e-4, f64::INFINITY).map(|h| h.0);
            let hb = b.nearest(&r, 1e-4, f64::INFINITY).map(|h| h.0);
            assert_eq!(ha.is_some(), hb.is_some());
            if let (Some(x), Some(y)) = (ha, hb) {
                assert!((x - y).abs() < 1e-9);
            }
        }
        assert!(a.inside(DVec3::new(0.5, 0.5, 0.5)) && !a.inside(DVec3::new(0.5, 1.5, 0.5)));
    }
}
