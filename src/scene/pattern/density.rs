//! `density_file df3 "file"`: a pattern read from a voxel file (POV-Ray's DF3 format), as
//! `density_pattern` and `Read_Density_File` in pattern.cpp.

/// The voxels of a DF3 file: its size and every value divided by the largest value of its
/// sample type (8, 16 or 32 bits), x fastest, then y, then z.
#[derive(Debug, Clone, PartialEq)]
pub struct DensityData {
    /// Voxels along x.
    pub sx: usize,
    /// Voxels along y.
    pub sy: usize,
    /// Voxels along z.
    pub sz: usize,
    /// The values in [0, 1].
    pub values: Vec<f64>,
}

impl DensityData {
    /// Reads a DF3 file: three big-endian 16-bit sizes, then the voxels, whose sample size
    /// (1, 2 or 4 bytes, big-endian) follows from the file length (`Read_Density_File`).
    pub fn parse(bytes: &[u8]) -> Result<DensityData, String> {
        if bytes.len() < 6 {
            return Err("Error reading density_file".into());
        }
        let size = |i: usize| u16::from_be_bytes([bytes[i], bytes[i + 1]]) as usize;
        let (sx, sy, sz) = (size(0), size(2), size(4));
        let data = &bytes[6..];
        let n = sx * sy * sz;
        let values: Vec<f64> = if n * 4 == data.len() {
            data.chunks_exact(4)
                .map(|c| u32::from_be_bytes([c[0], c[1], c[2], c[3]]) as f64 / u32::MAX as f64)
                .collect()
        } else if n * 2 == data.len() {
            data.chunks_exact(2)
                .map(|c| u16::from_be_bytes([c[0], c[1]]) as f64 / u16::MAX as f64)
                .collect()
        } else if n == data.len() {
            data.iter().map(|&v| v as f64 / u8::MAX as f64).collect()
        } else {
            return Err("Invalid density file size".into());
        };
        Ok(DensityData { sx, sy, sz, values })
    }

    fn at(&self, x: usize, y: usize, z: usize) -> f64 {
        self.values[z * self.sy * self.sx + y * self.sx + x]
    }

    /// The pattern value at `p` (`density_pattern`): 0 outside the unit cube `[0, 1)³`;
    /// inside, by `interpolation % 10`, the voxel under `p` (0), the trilinear blend of the
    /// eight around it (1), or (2 and others) the tricubic blend of the 64 around it, the
    /// neighbours wrapping around the file as POV-Ray's unsigned indices do; never below 0.
    pub fn value(&self, p: glam::DVec3, interpolation: i32) -> f64 {
        let (sx, sy, sz) = (self.sx, self.sy, self.sz);
        if sx == 0 || sy == 0 || sz == 0 {
            return 0.0;
        }
        let inside = |v: f64| (0.0..1.0).contains(&v);
        if !(inside(p.x) && inside(p.y) && inside(p.z)) {
            return 0.0;
        }
        let density = match interpolation % 10 {
            0 => {
                let x = (p.x * sx as f64) as usize;
                let y = (p.y * sy as f64) as usize;
                let z = (p.z * sz as f64) as usize;
                if x >= sx || y >= sy || z >= sz {
                    0.0
                } else {
                    self.at(x, y, z)
                }
            }
            1 => {
                let (mut xx, mut yy, mut zz) = (p.x * sx as f64, p.y * sy as f64, p.z * sz as f64);
                let (x1, y1, z1) = (xx as usize, yy as usize, zz as usize);
                let (x2, y2, z2) = ((x1 + 1) % sx, (y1 + 1) % sy, (z1 + 1) % sz);
                xx -= xx.floor();
                yy -= yy.floor();
                zz -= zz.floor();
                let (xi, yi) = (1.0 - xx, 1.0 - yy);
                let f = |x, y, z| self.at(x, y, z);
                ((f(x1, y1, z1) * xi + f(x2, y1, z1) * xx) * yi
                    + (f(x1, y2, z1) * xi + f(x2, y2, z1) * xx) * yy)
                    * (1.0 - zz)
                    + ((f(x1, y1, z2) * xi + f(x2, y1, z2) * xx) * yi
                        + (f(x1, y2, z2) * xi + f(x2, y2, z2) * xx) * yy)
                        * zz
            }
            _ => {
                let (mut xx, mut yy, mut zz) = (p.x * sx as f64, p.y * sy as f64, p.z * sz as f64);
                let (x1, y1, z1) = (xx as i64, yy as i64, zz as i64);
                xx -= xx.floor();
                yy -= yy.floor();
                zz -= zz.floor();
                // `zmax` on POV-Ray's unsigned `size_t`: the index one before the first
                // is 2⁶⁴ − 1, taken modulo the size like the others (not the last voxel).
                let wrap = |i: i64, m: usize| (i as u64 % m as u64) as usize;
                let k = [-1, 0, 1, 2].map(|d| wrap(z1 + d, sz));
                let mut grid = [[0f32; 4]; 4];
                for (i, row) in grid.iter_mut().enumerate() {
                    let ii = wrap(i as i64 + x1 - 1, sx);
                    for (j, cell) in row.iter_mut().enumerate() {
                        let jj = wrap(j as i64 + y1 - 1, sy);
                        let v = k.map(|kk| self.at(ii, jj, kk) as f32);
                        *cell = intp3(zz as f32, v[0], v[1], v[2], v[3]);
                    }
                }
                // The y blends (POV-Ray writes them over the first row, which it has read
                // by then).
                let ys = grid.map(|r| intp3(yy as f32, r[0], r[1], r[2], r[3]));
                intp3(xx as f32, ys[0], ys[1], ys[2], ys[3]) as f64
            }
        };
        density.max(0.0)
    }
}

/// `intp3`: the cubic through `fb` at 0 and `fc` at 1 with the slopes of the central
/// differences; the coefficients summed in double precision and kept in single, as the C
/// source's double constants make them, the polynomial in single precision.
fn intp3(t: f32, fa: f32, fb: f32, fc: f32, fd: f32) -> f32 {
    let b = (fc - fa) * 0.5;
    let d = (fd - fb) * 0.5;
    let diff = (fb - fc) as f64;
    let e = (2.0 * diff + b as f64 + d as f64) as f32;
    let f = (-3.0 * diff - 2.0 * b as f64 - d as f64) as f32;
    ((e * t + f) * t + b) * t + fb
}
