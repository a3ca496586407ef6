//! `text { ttf "font.ttf" "string" thickness, <offset> }` (POV-Ray `truetype.cpp`): the
//! glyph outlines of a TrueType font, closed contours of lines and quadratic Bézier
//! arcs in font units divided by the font's `unitsPerEm`, swept along z from 0 to the
//! thickness. POV-Ray makes one child per character in a union; here each character is an
//! [`Instance`] with its own transform, tested in string order. Points inside an odd
//! number of contours are inside.
//!
//! The font file is read with `ttf-parser`; the layout (advance, left side bearing,
//! kerning, offset), the contours and every intersection follow POV-Ray's own code.

use glam::{DVec2, DVec3};
use ttf_parser::{Face, GlyphId, OutlineBuilder, Tag};

use super::bcyl::{self, cmax, cmin};
use super::{Bounds, Geometry};
use crate::scene::geometry::{EPSILON, Ray};
use crate::scene::transform::Transform;
use crate::sdl::ast::TransformOp;

/// POV-Ray's `TTF_Tolerance`: the smallest distance a hit is accepted at, and the depth
/// margin of a glyph's bounding box.
const TTF_TOLERANCE: f64 = 1.0e-6;
/// POV-Ray's `COEFF_LIMIT` in `solve_quad`.
const COEFF_LIMIT: f64 = 1.0e-20;

/// The part of a text hit (the top two bits of `sub`).
const BOTTOM_HIT: u32 = 0;
const TOP_HIT: u32 = 1;
const LINE_HIT: u32 = 2;
const CURVE_HIT: u32 = 3;

/// Kerning subtable coverage bits (POV-Ray's `KERN_*`).
const KERN_HORIZONTAL: u16 = 0x01;
const KERN_MINIMUM: u16 = 0x02;
const KERN_CROSS_STREAM: u16 = 0x04;
const KERN_OVERRIDE: u16 = 0x08;

/// One piece of a glyph contour, in em units: a straight line `p0 → p1`, or the
/// quadratic arc from `p0` through control point `p1` to `p2`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    p0: DVec2,
    p1: DVec2,
    /// `Some` for an arc.
    p2: Option<DVec2>,
}

impl Segment {
    /// The arc's power-basis coefficients `[t², t, 1]` for x and y, formed as POV-Ray
    /// does (`xt2 = x0 - 2 x1 + x2`, `xt1 = 2 (x1 - x0)`, `xt0 = x0`).
    #[inline]
    fn quadric(&self, p2: DVec2) -> ([f64; 3], [f64; 3]) {
        let (p0, p1) = (self.p0, self.p1);
        (
            [p0.x - 2.0 * p1.x + p2.x, 2.0 * (p1.x - p0.x), p0.x],
            [p0.y - 2.0 * p1.y + p2.y, 2.0 * (p1.y - p0.y), p0.y],
        )
    }
}

/// One glyph: its contour pieces and its box in font units (POV-Ray's `GlyphStruct`, the
/// header bounds widened to every point as `ExtractGlyphOutline` does).
#[derive(Debug, Clone, PartialEq)]
struct Glyph {
    segments: Vec<Segment>,
    x_min: i16,
    y_min: i16,
    x_max: i16,
    y_max: i16,
}

/// One character of the string: its glyph and transform (POV-Ray's per-character
/// `TrueType` object).
#[derive(Debug, Clone, PartialEq)]
struct Instance {
    glyph: usize,
    /// Glyph → world: the place in the string, POV-Ray's tiny rotation, then the object's
    /// own transforms.
    transform: Transform,
    /// Index of the glyph's first segment in the numbering `sub` packs.
    first: usize,
    /// The glyph's box in its own space.
    lo: DVec3,
    hi: DVec3,
}

/// A `text` object.
#[derive(Debug, Clone, PartialEq)]
pub struct Text {
    glyphs: Vec<Glyph>,
    instances: Vec<Instance>,
    /// The extrusion thickness.
    depth: f64,
    /// Bits of the packed `sub` that hold the segment.
    seg_bits: u32,
}

/// How the string's characters were decoded (`global_settings { charset }`), which picks
/// the order the font's character maps are searched in (POV-Ray `OpenFontFile`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Charset {
    /// `charset ascii` (the default): Macintosh, Microsoft, Unicode platform maps.
    Ascii,
    /// `charset utf8` or `sys`: Unicode, Microsoft, Macintosh platform maps.
    Utf8,
}

/// The text object of `node`, its font read from `files` (POV-Ray `Parse_TrueType` with
/// `Locate_File`): the scene's folder, the current folder, the library paths, then
/// POV-Ray's own include folders; an error names every place looked in.
pub fn build(
    files: &crate::scene::build::FileResolver,
    node: &crate::sdl::ast::TextNode,
) -> Result<Text, String> {
    let mut paths = files.library_paths.to_vec();
    for p in crate::sdl::include::system_library_paths() {
        if !paths.contains(&p) {
            paths.push(p);
        }
    }
    // Links out of POV-Ray's own include folders are followed (see
    // `FileAccess::follow_link`); links in other folders (the scene's, `+L` ones) are not.
    let mut access = files.access.cloned();
    if let Some(a) = access.as_mut() {
        let with_ext = format!("{}.ttf", node.font);
        for d in crate::sdl::include::system_library_paths() {
            for name in [node.font.as_str(), with_ext.as_str()] {
                a.follow_link(&d, name);
            }
        }
    }
    // A built-in font is POV-Ray's own file: it is looked for in the library paths and
    // POV-Ray's include folders only, so a file of the same name beside the scene does
    // not replace it.
    let builtin_paths: Vec<_>;
    let (base_dir, library_paths) = if node.builtin.is_some() {
        builtin_paths = paths.iter().filter(|p| p.is_absolute()).cloned().collect();
        (None, builtin_paths.as_slice())
    } else {
        (files.base_dir, paths.as_slice())
    };
    let resolver = crate::scene::build::FileResolver {
        base_dir,
        library_paths,
        access: access.as_ref().or(files.access),
        ..*files
    };
    // A name without its `.ttf` is tried with it too, as POV-Ray's `Locate_File` does.
    let bytes = resolver
        .read(&node.font)
        .or_else(|e| {
            if std::path::Path::new(&node.font).extension().is_none() {
                resolver.read(&format!("{}.ttf", node.font)).map_err(|_| e)
            } else {
                Err(e)
            }
        })
        .map_err(|e| match node.builtin {
            Some(n) => format!(
                "built-in font {n} is POV-Ray's \"{}\", which was not found: {e} (Debian installs it with the povray-includes package)",
                node.font
            ),
            None => format!("cannot read font file \"{}\": {e}", node.font),
        })?;
    let charset = if node.utf8 {
        Charset::Utf8
    } else {
        Charset::Ascii
    };
    Text::new(&bytes, &node.chars, node.thickness, node.offset, charset)
        .map_err(|e| format!("cannot use font file \"{}\": {e}", node.font))
}

/// Collects a glyph's outline from `ttf-parser` in font units, one list of operations per
/// contour.
#[derive(Default)]
struct Collector {
    contours: Vec<Vec<Op>>,
}

/// One outline operation in font units.
#[derive(Debug, Clone, Copy)]
enum Op {
    Move(DVec2),
    Line(DVec2),
    Quad(DVec2, DVec2),
}

impl OutlineBuilder for Collector {
    fn move_to(&mut self, x: f32, y: f32) {
        self.contours
            .push(vec![Op::Move(DVec2::new(x.into(), y.into()))]);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        if let Some(c) = self.contours.last_mut() {
            c.push(Op::Line(DVec2::new(x.into(), y.into())));
        }
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        if let Some(c) = self.contours.last_mut() {
            c.push(Op::Quad(
                DVec2::new(x1.into(), y1.into()),
                DVec2::new(x.into(), y.into()),
            ));
        }
    }
    fn curve_to(&mut self, _: f32, _: f32, _: f32, _: f32, x: f32, y: f32) {
        // TrueType outlines have no cubics; a CFF font's would be cut to lines.
        self.line_to(x, y);
    }
    fn close(&mut self) {}
}

/// Reads the font and lays the string out.
struct Font<'a> {
    face: Face<'a>,
    units_per_em: u16,
    charset: Charset,
    /// Coverage of the first kerning subtable and the subtable count POV-Ray reads.
    kern_coverage: u16,
    kern_tables: u16,
    /// The raw `glyf` and parsed `loca` tables, to tell composite glyphs apart.
    glyf: Option<&'a [u8]>,
    loca: Option<ttf_parser::loca::Table<'a>>,
}

impl<'a> Font<'a> {
    fn new(bytes: &'a [u8], charset: Charset) -> Result<Font<'a>, String> {
        let face = Face::parse(bytes, 0).map_err(|e| format!("not a TrueType font ({e})"))?;
        let units_per_em = face.units_per_em();
        // POV-Ray `ProcessKernTable` reads the table as the Microsoft version: a 16-bit
        // version, the subtable count, then each subtable's version, length, coverage.
        let raw = face.raw_face();
        let (kern_tables, kern_coverage) = raw
            .table(Tag::from_bytes(b"kern"))
            .map(|k| {
                let u16_at = |o: usize| {
                    k.get(o..o + 2)
                        .map_or(0, |b| u16::from_be_bytes([b[0], b[1]]))
                };
                (u16_at(2), u16_at(8))
            })
            .unwrap_or((0, 0));
        let glyf = raw.table(Tag::from_bytes(b"glyf"));
        let loca = std::num::NonZeroU16::new(face.number_of_glyphs()).and_then(|n| {
            ttf_parser::loca::Table::parse(
                n,
                face.tables().head.index_to_location_format,
                raw.table(Tag::from_bytes(b"loca"))?,
            )
        });
        Ok(Font {
            face,
            units_per_em,
            charset,
            kern_coverage,
            kern_tables,
            glyf,
            loca,
        })
    }

    /// The glyph index of character `c` (POV-Ray `ProcessCharMap`): the first map of the
    /// first platform in the charset's order whose format is 0, 4 or 6 decides, 0 when
    /// none has the character; a format 4 map also tries `c + 0xF000` for `c < 0x100`.
    fn glyph_index(&self, c: u32) -> u16 {
        use ttf_parser::PlatformId as P;
        use ttf_parser::cmap::Format;
        let order: [P; 4] = match self.charset {
            Charset::Ascii => [P::Macintosh, P::Windows, P::Unicode, P::Windows],
            Charset::Utf8 => [P::Unicode, P::Windows, P::Macintosh, P::Windows],
        };
        let Some(cmap) = self.face.tables().cmap else {
            return 0;
        };
        for platform in order {
            for sub in cmap.subtables {
                if sub.platform_id != platform {
                    continue;
                }
                let look = |c: u32| sub.glyph_index(c).map_or(0, |g| g.0);
                match sub.format {
                    Format::ByteEncodingTable(_) | Format::TrimmedTableMapping(_) => {
                        return look(c);
                    }
                    Format::SegmentMappingToDeltaValues(_) => {
                        let g = look(c);
                        return if g == 0 && c < 0x100 {
                            look(c + 0xF000)
                        } else {
                            g
                        };
                    }
                    _ => {}
                }
            }
        }
        0
    }

    /// Whether glyph `g` is made of other glyphs (a negative contour count).
    fn is_composite(&self, g: u16) -> bool {
        let (Some(glyf), Some(loca)) = (self.glyf, self.loca) else {
            return false;
        };
        loca.glyph_range(GlyphId(g))
            .and_then(|r| glyf.get(r.start..r.start + 2))
            .is_some_and(|b| i16::from_be_bytes([b[0], b[1]]) < 0)
    }

    /// The glyph of index `g` for character `c` (POV-Ray `ExtractGlyphOutline` and
    /// `ConvertOutlineToGlyph`): a space has no outline and a zero box; an implied
    /// on-curve point between two control points is their midpoint taken in em units.
    fn glyph(&self, g: u16, c: u32) -> Glyph {
        let mut glyph = Glyph {
            segments: Vec::new(),
            x_min: 0,
            y_min: 0,
            x_max: 0,
            y_max: 0,
        };
        if c == u32::from(b' ') {
            return glyph;
        }
        let id = GlyphId(g);
        if let Some(r) = self.face.tables().glyf.and_then(|t| t.bbox(id)) {
            (glyph.x_min, glyph.y_min, glyph.x_max, glyph.y_max) =
                (r.x_min, r.y_min, r.x_max, r.y_max);
        }
        let mut col = Collector::default();
        self.face.outline_glyph(id, &mut col);
        let em = f64::from(self.units_per_em);
        let composite = self.is_composite(g);
        // POV-Ray widens the box with each point: in font units for a simple glyph, in
        // em units (truncated to whole font units) for a composite one.
        let mut widen = |p: DVec2| {
            let (x, y) = if composite {
                (p.x / em, p.y / em)
            } else {
                (p.x, p.y)
            };
            if x > f64::from(glyph.x_max) {
                glyph.x_max = x as i16;
            }
            if x < f64::from(glyph.x_min) {
                glyph.x_min = x as i16;
            }
            if y > f64::from(glyph.y_max) {
                glyph.y_max = y as i16;
            }
            if y < f64::from(glyph.y_min) {
                glyph.y_min = y as i16;
            }
        };
        let scaled = |p: DVec2| DVec2::new(p.x / em, p.y / em);
        for ops in &col.contours {
            let mut cur = DVec2::ZERO;
            for (k, op) in ops.iter().enumerate() {
                match *op {
                    Op::Move(p) => {
                        widen(p);
                        cur = scaled(p);
                    }
                    Op::Line(p) => {
                        widen(p);
                        let p1 = scaled(p);
                        glyph.segments.push(Segment {
                            p0: cur,
                            p1,
                            p2: None,
                        });
                        cur = p1;
                    }
                    Op::Quad(ctrl, p) => {
                        widen(ctrl);
                        let c1 = scaled(ctrl);
                        let implied = match ops.get(k + 1) {
                            Some(Op::Quad(next, _)) => {
                                let (a, b) = (ctrl.as_vec2(), next.as_vec2());
                                let mid = a + (b - a) * 0.5;
                                (mid.as_dvec2() == p).then_some(*next)
                            }
                            _ => None,
                        };
                        let p2 = match implied {
                            Some(next) => {
                                let c2 = scaled(next);
                                DVec2::new(0.5 * (c1.x + c2.x), 0.5 * (c1.y + c2.y))
                            }
                            None => {
                                widen(p);
                                scaled(p)
                            }
                        };
                        glyph.segments.push(Segment {
                            p0: cur,
                            p1: c1,
                            p2: Some(p2),
                        });
                        cur = p2;
                    }
                }
            }
        }
        glyph
    }

    /// The horizontal kerning of glyph `left` followed by `right` (POV-Ray's loop in
    /// `ProcessNewTTF`): every format 0 subtable is searched in file order, each read with
    /// the first subtable's coverage bits, as there.
    fn kerning(&self, left: u16, right: u16) -> (i16, i16) {
        let mut kx: i16 = 0;
        let mut ky: i16 = 0;
        let min = (-i32::from(self.units_per_em)) as i16;
        let (mut min_x, mut min_y) = (min, min);
        let coverage = self.kern_coverage;
        if let Some(kern) = self.face.tables().kern {
            for sub in kern
                .subtables
                .into_iter()
                .take(usize::from(self.kern_tables))
            {
                if coverage & KERN_HORIZONTAL == 0 {
                    continue;
                }
                let ttf_parser::kern::Format::Format0(ref f) = sub.format else {
                    continue;
                };
                // A linear search that stops at the first pair of a later left glyph:
                // some fonts' pairs are not sorted on the right glyph, which a binary
                // search would miss.
                let mut found = None;
                for pair in f.pairs {
                    if pair.left().0 == left && pair.right().0 == right {
                        found = Some(pair.value);
                        break;
                    } else if pair.left().0 > left {
                        break;
                    }
                }
                let Some(v) = found else {
                    continue;
                };
                if coverage & KERN_MINIMUM != 0 {
                    if coverage & KERN_CROSS_STREAM != 0 {
                        min_y = v;
                    } else {
                        min_x = v;
                    }
                } else if coverage & KERN_CROSS_STREAM != 0 {
                    if v == i16::MIN {
                        ky = 0;
                    } else if coverage & KERN_OVERRIDE != 0 {
                        ky = v;
                    } else {
                        ky = ky.wrapping_add(v);
                    }
                } else if coverage & KERN_OVERRIDE != 0 {
                    kx = v;
                } else {
                    kx = kx.wrapping_add(v);
                }
            }
        }
        (kx.max(min_x), ky.max(min_y))
    }

    /// Advance width and left side bearing of glyph `g` in font units.
    fn metrics(&self, g: u16) -> (i32, i32) {
        let id = GlyphId(g);
        (
            i32::from(self.face.glyph_hor_advance(id).unwrap_or(0)),
            i32::from(self.face.glyph_hor_side_bearing(id).unwrap_or(0)),
        )
    }
}

impl Text {
    /// The text of `chars` (decoded by [`decode_string`]) in the font file `bytes`,
    /// `depth` thick, with `offset` added after each character (POV-Ray
    /// `Parser::Parse_TrueType` and `TrueType::ProcessNewTTF`): the first glyph starts at
    /// the origin, each next one at the previous advance plus its left side bearing and
    /// kerning; then the whole is turned by POV-Ray's `<0.001, 0.001, 0.001>` degrees.
    pub fn new(
        bytes: &[u8],
        chars: &[u32],
        depth: f64,
        offset: DVec3,
        charset: Charset,
    ) -> Result<Text, String> {
        let font = Font::new(bytes, charset)?;
        let funit = 1.0 / f64::from(font.units_per_em);
        let mut glyphs: Vec<Glyph> = Vec::new();
        // The glyph cache of `ProcessCharacter`: (character, glyph index, slot), newest
        // first.
        let mut cache: Vec<(u32, u16, usize)> = Vec::new();
        let mut instances = Vec::with_capacity(chars.len());
        let mut total = DVec3::ZERO;
        let mut last_index: u16 = 0;
        let mut first = 0;
        for (i, &c) in chars.iter().enumerate() {
            let (index, slot) = if let Some(&(_, g, s)) = cache.iter().find(|e| e.0 == c) {
                (g, s)
            } else {
                let g = font.glyph_index(c);
                if let Some(&(_, _, s)) = cache.iter().find(|e| e.1 == g) {
                    (g, s)
                } else {
                    glyphs.push(font.glyph(g, c));
                    cache.insert(0, (c, g, glyphs.len() - 1));
                    (g, glyphs.len() - 1)
                }
            };
            let glyph = &glyphs[slot];
            let (advance, lsb) = font.metrics(index);
            let x_min = i32::from(glyph.x_min);
            let place = if i == 0 {
                total.x = -f64::from(glyph.x_min) * funit;
                let place = total;
                total.x = f64::from(advance - lsb) * funit;
                place
            } else {
                let (kx, ky) = font.kerning(last_index, index);
                let place = DVec3::new(
                    total.x + f64::from(lsb - x_min + i32::from(kx)) * funit,
                    total.y + f64::from(ky) * funit,
                    0.0,
                );
                total.x += f64::from(advance + i32::from(kx)) * funit;
                place
            };
            total += offset;
            let lo = DVec3::new(
                f64::from(glyph.x_min) * funit,
                f64::from(glyph.y_min) * funit,
                -TTF_TOLERANCE,
            );
            let hi = DVec3::new(
                f64::from(glyph.x_max) * funit,
                f64::from(glyph.y_max) * funit,
                depth + TTF_TOLERANCE,
            );
            instances.push(Instance {
                glyph: slot,
                transform: Transform::from_op(&TransformOp::Translate(place)),
                first,
                lo,
                hi,
            });
            first += glyph.segments.len();
            last_index = index;
        }
        let mut text = Text {
            glyphs,
            instances,
            depth,
            seg_bits: (usize::BITS - first.saturating_sub(1).leading_zeros()).clamp(1, 26),
        };
        let op = TransformOp::Rotate(DVec3::splat(0.001));
        text.transform(&Transform::from_op(&op), &op);
        Ok(text)
    }

    /// How many characters the text has.
    pub fn len(&self) -> usize {
        self.instances.len()
    }

    /// Whether the string was empty.
    pub fn is_empty(&self) -> bool {
        self.instances.is_empty()
    }
}

/// The roots in `[min, max]` of `x[0] s² − x[1] s + x[2] = 0` (POV-Ray
/// `TrueType::solve_quad`, whose sign convention on the middle coefficient this keeps):
/// no root for a discriminant below ε, the `+√` root first.
fn solve_quad(x: &[f64; 3], min: f64, max: f64) -> ([f64; 2], usize) {
    let (a, b, c) = (x[0], -x[1], x[2]);
    let mut y = [0.0; 2];
    if a.abs() < COEFF_LIMIT {
        if b.abs() < COEFF_LIMIT {
            return (y, 0);
        }
        let q = c / b;
        if q >= min && q <= max {
            y[0] = q;
            return (y, 1);
        }
        return (y, 0);
    }
    let d = b * b - 4.0 * a * c;
    if d < EPSILON {
        return (y, 0);
    }
    let d = d.sqrt();
    let t = 2.0 * a;
    let q = (b + d) / t;
    if q >= min && q <= max {
        y[0] = q;
        let q = (b - d) / t;
        if q >= min && q <= max {
            y[1] = q;
            return (y, 2);
        }
        return (y, 1);
    }
    let q = (b - d) / t;
    if q >= min && q <= max {
        y[0] = q;
        return (y, 1);
    }
    (y, 0)
}

/// Whether `(x, y)` is inside the glyph's contours by the parity of crossings of the ray
/// towards +x (POV-Ray `TrueType::Inside_Glyph`, with its tests on lines and arcs).
fn inside_glyph(x: f64, y: f64, glyph: &Glyph) -> bool {
    let mut crossings = 0u32;
    for s in &glyph.segments {
        let (x0, y0) = (s.p0.x, s.p0.y);
        let (x1, y1) = (s.p1.x, s.p1.y);
        match s.p2 {
            None => {
                if y0 == y1 {
                    continue;
                }
                let qi = y0 < y;
                let qj = y1 < y;
                if qi == qj {
                    continue;
                }
                let ri = x0 > x;
                let rj = x1 > x;
                if ri && rj {
                    crossings += 1;
                    continue;
                }
                if !ri && !rj {
                    continue;
                }
                let m = (y1 - y0) / (x1 - x0);
                let b = (y1 - y) - m * (x1 - x);
                if b / m < EPSILON {
                    crossings += 1;
                }
            }
            Some(p2) => {
                let (x2, y2) = (p2.x, p2.y);
                if (y0 < y && y1 < y && y2 < y) || (y0 > y && y1 > y && y2 > y) {
                    continue;
                }
                let yt = [y0 - 2.0 * y1 + y2, 2.0 * (y1 - y0), y0 - y];
                let (mut roots, mut k) = solve_quad(&yt, 0.0, 1.0);
                let mut ri = 0;
                while ri < k {
                    let r = roots[ri];
                    let discard = if r <= EPSILON {
                        (y <= y0 && y < y1) || (y >= y0 && y > y1)
                    } else if r >= 1.0 - EPSILON {
                        (y < y2 && y < y1) || (y > y2 && y > y1)
                    } else {
                        false
                    };
                    if discard {
                        k -= 1;
                        if k > ri {
                            roots[ri] = roots[ri + 1];
                        }
                        continue;
                    }
                    ri += 1;
                }
                let xt = [x0 - 2.0 * x1 + x2, 2.0 * (x1 - x0), x0];
                for &t in &roots[..k] {
                    let xc = (xt[0] * t + xt[1]) * t + xt[2];
                    if xc > x {
                        crossings += 1;
                    }
                }
            }
        }
    }
    crossings & 1 != 0
}

/// Whether the ray `p + t·d` passes the box `lo..hi` (slightly widened) at all.
fn passes_box(p: DVec3, d: DVec3, lo: DVec3, hi: DVec3) -> bool {
    let pad = (hi - lo).abs().max_element() * 1e-7 + 1e-9;
    let (lo, hi) = (lo - pad, hi + pad);
    let mut tmin = f64::NEG_INFINITY;
    let mut tmax = f64::INFINITY;
    for a in 0..3 {
        if d[a] == 0.0 {
            if p[a] < lo[a] || p[a] > hi[a] {
                return false;
            }
            continue;
        }
        let t1 = (lo[a] - p[a]) / d[a];
        let t2 = (hi[a] - p[a]) / d[a];
        tmin = cmax(tmin, cmin(t1, t2));
        tmax = cmin(tmax, cmax(t1, t2));
    }
    tmax >= tmin && tmax > 0.0
}

impl Text {
    /// Every hit of the local ray `p + t·d` with one glyph (POV-Ray
    /// `TrueType::GlyphIntersect`): the bottom (z = 0) and top (z = depth) faces first,
    /// then the walls along each contour piece, lines through their two-point equation,
    /// arcs through the quadratic of the ray's implicit line.
    fn glyph_hits(&self, inst: &Instance, p: DVec3, d: DVec3, hit: &mut dyn FnMut(f64, u32)) {
        let glyph = &self.glyphs[inst.glyph];
        let depth = self.depth;
        // POV-Ray `GetZeroOneHits`.
        let (mut t0, mut t1) = (-1.0, -1.0);
        if d.z.abs() >= EPSILON {
            let mut t = -p.z / d.z;
            if inside_glyph(p.x + t * d.x, p.y + t * d.y, glyph) {
                t0 = t;
            }
            t += depth / d.z;
            if inside_glyph(p.x + t * d.x, p.y + t * d.y, glyph) {
                t1 = t;
            }
        }
        // POV-Ray tests `t > 0` and then `t > TTF_Tolerance`; the second decides.
        if t0 > TTF_TOLERANCE {
            hit(t0, BOTTOM_HIT << 30);
        }
        if t1 > TTF_TOLERANCE {
            hit(t1, TOP_HIT << 30);
        }
        let dirflag = if d.x.abs() < EPSILON {
            if d.y.abs() < EPSILON {
                return;
            }
            false
        } else {
            true
        };
        let a = d.y;
        let b = -d.x;
        let c = p.y * d.x - p.x * d.y;
        for (k, s) in glyph.segments.iter().enumerate() {
            let (x0, y0) = (s.p0.x, s.p0.y);
            let (x1, y1) = (s.p1.x, s.p1.y);
            let seg = inst.first + k;
            match s.p2 {
                None => {
                    let d0 = x1 - x0;
                    let d1 = y1 - y0;
                    let den = d1 * d.x - d0 * d.y;
                    if den.abs() < EPSILON {
                        continue;
                    }
                    let u = (d.x * (p.y - y0) - d.y * (p.x - x0)) / den;
                    if !(0.0..=1.0).contains(&u) {
                        continue;
                    }
                    let t = if dirflag {
                        ((x0 + u * d0) - p.x) / d.x
                    } else {
                        ((y0 + u * d1) - p.y) / d.y
                    };
                    let z = p.z + t * d.z;
                    if z >= 0.0 && z <= depth && t > TTF_TOLERANCE {
                        hit(t, bcyl::pack(LINE_HIT, seg, 0.0, self.seg_bits));
                    }
                }
                Some(p2) => {
                    let (xt, yt) = s.quadric(p2);
                    let cq = [
                        a * xt[0] + b * yt[0],
                        a * xt[1] + b * yt[1],
                        a * xt[2] + b * yt[2] + c,
                    ];
                    let (roots, n) = solve_quad(&cq, 0.0, 1.0);
                    for &r in &roots[..n] {
                        let t = if dirflag {
                            ((r * r * xt[0] + r * xt[1] + xt[2]) - p.x) / d.x
                        } else {
                            ((r * r * yt[0] + r * yt[1] + yt[2]) - p.y) / d.y
                        };
                        let z = p.z + t * d.z;
                        if z >= 0.0 && z <= depth && t > TTF_TOLERANCE {
                            hit(t, bcyl::pack(CURVE_HIT, seg, r, self.seg_bits));
                        }
                    }
                }
            }
        }
    }

    /// The character and segment of the packed global segment number `seg`.
    fn locate(&self, seg: usize) -> Option<(&Instance, &Segment)> {
        let i = self.instances.partition_point(|inst| inst.first <= seg);
        let inst = self.instances.get(i.checked_sub(1)?)?;
        let s = self.glyphs[inst.glyph].segments.get(seg - inst.first)?;
        Some((inst, s))
    }
}

impl Geometry for Text {
    /// Each character in string order (POV-Ray's union of them), skipping those whose box
    /// the ray misses.
    fn intersections(&self, ray: &Ray, hit: &mut dyn FnMut(f64, u32)) {
        for inst in &self.instances {
            let (p, d) = super::local_ray(&inst.transform, ray);
            if passes_box(p, d, inst.lo, inst.hi) {
                self.glyph_hits(inst, p, d, hit);
            }
        }
    }

    /// Inside one of the characters: between z = 0 and the depth and inside its glyph
    /// (POV-Ray `TrueType::Inside`).
    fn inside(&self, p: DVec3) -> bool {
        self.instances.iter().any(|inst| {
            let q = inst.transform.inverse_point(p);
            q.z >= 0.0 && q.z <= self.depth && inside_glyph(q.x, q.y, &self.glyphs[inst.glyph])
        })
    }

    /// `−z` / `+z` on the faces, the line's or arc's tangent turned a quarter on the walls
    /// (the normals POV-Ray's `GlyphIntersect` stores), the arc parameter recovered to
    /// full precision from the hit point.
    fn normal(&self, p: DVec3, sub: u32) -> DVec3 {
        let (kind, seg, w0) = bcyl::unpack(sub, self.seg_bits);
        let t = self
            .instances
            .first()
            .map_or(Transform::IDENTITY, |i| i.transform);
        let n = match kind {
            BOTTOM_HIT => DVec3::NEG_Z,
            TOP_HIT => DVec3::Z,
            _ => {
                let Some((inst, s)) = self.locate(seg) else {
                    return t.normal(DVec3::Z).normalize();
                };
                match s.p2 {
                    None => DVec3::new(s.p1.y - s.p0.y, -(s.p1.x - s.p0.x), 0.0),
                    Some(p2) => {
                        let (xt, yt) = s.quadric(p2);
                        let q = inst.transform.inverse_point(p);
                        let w = bcyl::refine(
                            w0,
                            bcyl::quantum(self.seg_bits),
                            [
                                ([0.0, xt[0], xt[1], xt[2]], q.x),
                                ([0.0, yt[0], yt[1], yt[2]], q.y),
                            ],
                        );
                        DVec3::new(2.0 * yt[0] * w + yt[1], -2.0 * xt[0] * w - xt[1], 0.0)
                    }
                }
            }
        };
        // Every character's transform differs from the first only by a translation.
        t.normal(n).normalize()
    }

    /// The union of the characters' boxes (POV-Ray `TrueType::Compute_BBox`: the glyph
    /// box in font units, `−TTF_Tolerance..depth + TTF_Tolerance` deep).
    fn bounds(&self) -> Option<Bounds> {
        let mut out: Option<Bounds> = None;
        for inst in &self.instances {
            let (lo, hi) = inst.transform.bounds(inst.lo, inst.hi);
            out = Some(match out {
                None => (lo, hi),
                Some((a, b)) => (a.min(lo), b.max(hi)),
            });
        }
        Some(out.unwrap_or((DVec3::ZERO, DVec3::ZERO)))
    }

    /// Every transform is kept as a matrix, composed onto each character's.
    fn transform(&mut self, t: &Transform, _: &TransformOp) {
        for inst in &mut self.instances {
            inst.transform = inst.transform.then(t);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit square glyph as lines, counter-clockwise.
    fn square() -> Glyph {
        let p = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ];
        Glyph {
            segments: (0..4)
                .map(|i| Segment {
                    p0: p[i],
                    p1: p[(i + 1) % 4],
                    p2: None,
                })
                .collect(),
            x_min: 0,
            y_min: 0,
            x_max: 1,
            y_max: 1,
        }
    }

    fn text_of(glyph: Glyph, depth: f64) -> Text {
        Text {
            glyphs: vec![glyph],
            instances: vec![Instance {
                glyph: 0,
                transform: Transform::IDENTITY,
                first: 0,
                lo: DVec3::new(0.0, 0.0, -TTF_TOLERANCE),
                hi: DVec3::new(1.0, 1.0, depth + TTF_TOLERANCE),
            }],
            depth,
            seg_bits: 2,
        }
    }

    #[test]
    fn a_square_glyph_is_a_box() {
        let t = text_of(square(), 0.5);
        assert!(t.inside(DVec3::new(0.5, 0.5, 0.25)));
        assert!(!t.inside(DVec3::new(1.5, 0.5, 0.25)));
        assert!(!t.inside(DVec3::new(0.5, 0.5, 0.75)));
        let ray = Ray::new(DVec3::new(0.5, 0.5, -2.0), DVec3::Z);
        let mut hits = Vec::new();
        t.intersections(&ray, &mut |d, s| hits.push((d, s)));
        assert_eq!(hits.len(), 2);
        assert!((hits[0].0 - 2.0).abs() < 1e-12 && (hits[1].0 - 2.5).abs() < 1e-12);
        assert_eq!(t.normal(DVec3::new(0.5, 0.5, 0.0), hits[0].1), DVec3::NEG_Z);
        // Through the side walls along x.
        let ray = Ray::new(DVec3::new(-1.0, 0.5, 0.25), DVec3::X);
        let mut hits = Vec::new();
        t.intersections(&ray, &mut |d, s| hits.push((d, s)));
        let mut ts: Vec<f64> = hits.iter().map(|h| h.0).collect();
        ts.sort_by(f64::total_cmp);
        assert_eq!(ts.len(), 2);
        assert!((ts[0] - 1.0).abs() < 1e-12 && (ts[1] - 2.0).abs() < 1e-12);
        let n = t.normal(DVec3::new(0.0, 0.5, 0.25), hits[0].1);
        assert!((n.x.abs() - 1.0).abs() < 1e-12, "{n}");
    }

    #[test]
    fn an_arc_bounds_a_half_disc() {
        // The arc from (0,0) through (0.5,1) to (1,0), closed by the base line.
        let g = Glyph {
            segments: vec![
                Segment {
                    p0: DVec2::new(0.0, 0.0),
                    p1: DVec2::new(0.5, 1.0),
                    p2: Some(DVec2::new(1.0, 0.0)),
                },
                Segment {
                    p0: DVec2::new(1.0, 0.0),
                    p1: DVec2::new(0.0, 0.0),
                    p2: None,
                },
            ],
            x_min: 0,
            y_min: 0,
            x_max: 1,
            y_max: 1,
        };
        // The arc's top is at y = 0.5.
        assert!(inside_glyph(0.5, 0.49, &g));
        assert!(!inside_glyph(0.5, 0.51, &g));
        let t = text_of(g, 1.0);
        let ray = Ray::new(DVec3::new(0.5, 2.0, 0.5), DVec3::NEG_Y);
        let mut hits = Vec::new();
        t.intersections(&ray, &mut |d, s| hits.push((d, s)));
        let (d, s) = hits
            .iter()
            .copied()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap();
        assert!((d - 1.5).abs() < 1e-12, "{d}");
        let n = t.normal(DVec3::new(0.5, 0.5, 0.5), s);
        assert!((n.y.abs() - 1.0).abs() < 1e-9, "{n}");
    }

    #[test]
    fn garbage_is_not_a_font() {
        assert!(Text::new(b"not a font", &[65], 1.0, DVec3::ZERO, Charset::Ascii).is_err());
    }

    /// POV-Ray's own fonts, where installed (they ship with POV-Ray, not with povrs).
    fn system_font(name: &str) -> Option<Vec<u8>> {
        let found = crate::sdl::include::system_library_paths()
            .into_iter()
            .find_map(|d| std::fs::read(d.join(name)).ok());
        if found.is_none() {
            assert!(
                std::env::var_os("CI").is_none(),
                "POV-Ray's {name} is needed on CI"
            );
            eprintln!("skipped: POV-Ray's {name} is not installed");
        }
        found
    }

    #[test]
    fn timrom_lays_out_left_to_right() {
        let Some(bytes) = system_font("timrom.ttf") else {
            return;
        };
        let t = Text::new(&bytes, &[65, 86, 32, 65], 1.0, DVec3::ZERO, Charset::Ascii).unwrap();
        assert_eq!(t.len(), 4);
        // The space has no outline; both `A`s share a glyph.
        assert_eq!(t.glyphs.len(), 3);
        let xs: Vec<f64> = t
            .instances
            .iter()
            .map(|i| i.transform.point(DVec3::ZERO).x)
            .collect();
        assert!(xs.windows(2).all(|w| w[0] < w[1]), "{xs:?}");
        // The first glyph starts at the origin.
        let (lo, _) = t.instances[0]
            .transform
            .bounds(t.instances[0].lo, t.instances[0].hi);
        assert!(lo.x.abs() < 1e-4, "{lo}");
        let (lo, hi) = t.bounds().unwrap();
        assert!(lo.z < 0.0 && hi.z > 1.0 && hi.y > 0.5 && hi.y < 1.0);
    }
}
