//! The head as one vertex list split into surfaces: per-vertex tags, per-triangle
//! materials, smooth normals and the left/right mirror map.

use glam::Vec3;

use crate::materials::Material;
use crate::math::mirror;

/// A side of the character, named from the character's own point of view.
/// `Left` is +X in the generated head (and in the canonical face mesh).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The character's own left: +X.
    Left,
    /// The character's own right: −X.
    Right,
}

impl Side {
    /// The other side.
    pub fn flip(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
}

/// Which piece of the head a vertex belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Part {
    /// The canonical face mask (skin and lips).
    Face,
    /// The fill that closes the mask into a skull, under the chin and behind.
    Scalp,
    /// The neck stub.
    Neck,
    /// A simple ear.
    Ear(Side),
    /// The hair cap.
    Hair,
    /// The strip that seals an eye opening against the eyeball; `inner` marks the ring
    /// that lies just under the eyeball's surface.
    LidMargin { side: Side, inner: bool },
    /// The mouth cavity behind the lips; ring 0 coincides with the lip cut.
    MouthBag { ring: u8 },
    /// Upper teeth; `facet` tells apart coincident vertices of different faces.
    TeethUpper { facet: u8 },
    /// Lower teeth, carried by the jaw.
    TeethLower { facet: u8 },
    /// The tongue, carried by the jaw.
    Tongue,
    /// An eyeball; `layer` 0 pupil, 1 iris, 2 sclera (coincident rings where two layers
    /// meet belong to different layers).
    Eye { side: Side, layer: u8 },
}

/// Which lip a vertex on (or behind) the lip cut belongs to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lip {
    /// Not on the cut.
    None,
    /// On the upper lip's side of the cut.
    Upper,
    /// On the lower lip's side of the cut.
    Lower,
    /// A mouth corner, shared by both lips.
    Corner,
}

/// Which eyelid edge a vertex lies on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lid {
    /// Not on a lid edge.
    None,
    /// On the upper lid's edge of the eye opening on that side.
    Upper(Side),
    /// On the lower lid's edge.
    Lower(Side),
    /// An eye corner (shared by both lids).
    Corner(Side),
}

/// What the target fields need to know about a vertex besides its position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tag {
    /// The piece it belongs to.
    pub part: Part,
    /// Its lip, for vertices on the lip cut and the mouth cavity.
    pub lip: Lip,
    /// Its lid edge, for vertices on an eye opening.
    pub lid: Lid,
    /// A position the vertex follows: for a lid margin's inner ring, the lid-edge vertex
    /// it hangs from; for the mouth cavity, the lip-cut vertex its ring started from.
    pub anchor: Vec3,
}

impl Tag {
    /// A tag with no lip, lid or anchor.
    pub fn plain(part: Part) -> Tag {
        Tag {
            part,
            lip: Lip::None,
            lid: Lid::None,
            anchor: Vec3::ZERO,
        }
    }

    /// The tag of the mirror-image vertex.
    pub fn mirrored(&self) -> Tag {
        let part = match self.part {
            Part::Ear(s) => Part::Ear(s.flip()),
            Part::LidMargin { side, inner } => Part::LidMargin {
                side: side.flip(),
                inner,
            },
            Part::Eye { side, layer } => Part::Eye {
                side: side.flip(),
                layer,
            },
            p => p,
        };
        let lid = match self.lid {
            Lid::None => Lid::None,
            Lid::Upper(s) => Lid::Upper(s.flip()),
            Lid::Lower(s) => Lid::Lower(s.flip()),
            Lid::Corner(s) => Lid::Corner(s.flip()),
        };
        Tag {
            part,
            lip: self.lip,
            lid,
            anchor: mirror(self.anchor),
        }
    }
}

/// How a surface's normals are made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shading {
    /// Area-weighted average of the adjacent triangles' normals.
    Smooth,
    /// Pointing away from a centre (spheres), so duplicated seams shade alike.
    Radial(Vec3),
}

/// A connected piece of geometry whose normals are smoothed together.
pub struct Surface {
    /// Its name, for messages.
    pub name: String,
    /// Triangles as indices into the model's vertex list.
    pub triangles: Vec<[u32; 3]>,
    /// One material per triangle.
    pub materials: Vec<Material>,
    /// How its normals are made.
    pub shading: Shading,
}

/// All vertices of the head and the surfaces over them.
#[derive(Default)]
pub struct Model {
    /// Positions, in centimetres, in the canonical mesh's frame.
    pub positions: Vec<Vec3>,
    /// One tag per vertex.
    pub tags: Vec<Tag>,
    /// The surfaces; every vertex belongs to exactly one.
    pub surfaces: Vec<Surface>,
}

/// A surface under construction with its own local vertex indices.
pub struct Piece {
    /// Positions, in centimetres.
    pub positions: Vec<Vec3>,
    /// One tag per vertex.
    pub tags: Vec<Tag>,
    /// Triangles over the local indices.
    pub triangles: Vec<[u32; 3]>,
    /// One material per triangle.
    pub materials: Vec<Material>,
}

impl Piece {
    /// An empty piece.
    pub fn new() -> Piece {
        Piece {
            positions: Vec::new(),
            tags: Vec::new(),
            triangles: Vec::new(),
            materials: Vec::new(),
        }
    }

    /// Adds a vertex and returns its local index.
    pub fn vertex(&mut self, p: Vec3, tag: Tag) -> u32 {
        self.positions.push(p);
        self.tags.push(tag);
        (self.positions.len() - 1) as u32
    }

    /// Adds a triangle, wound so that its normal points away from `inside`
    /// (or toward it when `facing_in`).
    pub fn triangle(&mut self, t: [u32; 3], m: Material, inside: Vec3, facing_in: bool) {
        let [a, b, c] = t.map(|i| self.positions[i as usize]);
        let n = (b - a).cross(c - a);
        let out = (a + b + c) / 3.0 - inside;
        let flip = (n.dot(out) < 0.0) != facing_in;
        self.triangles
            .push(if flip { [t[0], t[2], t[1]] } else { t });
        self.materials.push(m);
    }

    /// Adds a quad a-b-c-d as two triangles split along its shorter diagonal (so mirror-
    /// image quads split alike), oriented as [`Piece::triangle`] does.
    pub fn quad(&mut self, q: [u32; 4], m: Material, inside: Vec3, facing_in: bool) {
        let p = q.map(|i| self.positions[i as usize]);
        if (p[0] - p[2]).length_squared() <= (p[1] - p[3]).length_squared() {
            self.triangle([q[0], q[1], q[2]], m, inside, facing_in);
            self.triangle([q[0], q[2], q[3]], m, inside, facing_in);
        } else {
            self.triangle([q[0], q[1], q[3]], m, inside, facing_in);
            self.triangle([q[1], q[2], q[3]], m, inside, facing_in);
        }
    }
}

impl Model {
    /// Appends a piece as a surface; returns the global index of its first vertex.
    pub fn add(&mut self, name: &str, piece: Piece, shading: Shading) -> u32 {
        let base = self.positions.len() as u32;
        self.positions.extend(piece.positions);
        self.tags.extend(piece.tags);
        self.surfaces.push(Surface {
            name: name.to_string(),
            triangles: piece
                .triangles
                .iter()
                .map(|t| t.map(|i| i + base))
                .collect(),
            materials: piece.materials,
            shading,
        });
        base
    }

    /// For every vertex, the index of its mirror image (x → −x with the mirrored tag).
    /// Fails when the geometry is not symmetric.
    pub fn mirror_map(&self) -> Result<Vec<u32>, String> {
        const TOL: f32 = 1e-3;
        let n = self.positions.len();
        let mut order: Vec<u32> = (0..n as u32).collect();
        order.sort_by(|&a, &b| {
            self.positions[a as usize]
                .y
                .total_cmp(&self.positions[b as usize].y)
        });
        let mut map = vec![u32::MAX; n];
        for (i, slot) in map.iter_mut().enumerate() {
            let want = mirror(self.positions[i]);
            let want_tag = self.tags[i].mirrored();
            let start = order.partition_point(|&k| self.positions[k as usize].y < want.y - TOL);
            let found = order[start..]
                .iter()
                .take_while(|&&k| self.positions[k as usize].y <= want.y + TOL)
                .copied()
                .filter(|&k| {
                    (self.positions[k as usize] - want).abs().max_element() <= TOL
                        && tags_match(&self.tags[k as usize], &want_tag)
                })
                .min_by(|&a, &b| {
                    let da = (self.positions[a as usize] - want).length_squared();
                    let db = (self.positions[b as usize] - want).length_squared();
                    da.total_cmp(&db).then(a.cmp(&b))
                });
            *slot = found.ok_or_else(|| {
                format!(
                    "vertex {i} of the {} at {:?} ({:?}) has no mirror image",
                    self.surface_of(i as u32),
                    self.positions[i],
                    self.tags[i]
                )
            })?;
        }
        for (i, &j) in map.iter().enumerate() {
            if map[j as usize] as usize != i {
                return Err(format!("mirror map is not an involution at vertex {i}"));
            }
        }
        Ok(map)
    }

    /// Makes positions exactly symmetric: vertices on −X copy their mirror image.
    pub fn symmetrize(&mut self, map: &[u32]) {
        for (i, &j) in map.iter().enumerate() {
            let j = j as usize;
            if j == i {
                self.positions[i].x = 0.0;
            } else if self.positions[i].x < 0.0 {
                self.positions[i] = mirror(self.positions[j]);
            }
        }
    }

    /// Unit normals of every vertex for the given positions (per surface), made exactly
    /// symmetric through `map` when `symmetric` is set.
    pub fn normals(&self, positions: &[Vec3], map: &[u32], symmetric: bool) -> Vec<Vec3> {
        let mut acc = vec![Vec3::ZERO; positions.len()];
        let mut radial: Vec<Option<Vec3>> = vec![None; positions.len()];
        for s in &self.surfaces {
            for t in &s.triangles {
                match s.shading {
                    Shading::Smooth => {
                        let [a, b, c] = t.map(|i| positions[i as usize]);
                        let n = (b - a).cross(c - a);
                        for &i in t {
                            acc[i as usize] += n;
                        }
                    }
                    Shading::Radial(c) => {
                        for &i in t {
                            radial[i as usize] = Some(c);
                        }
                    }
                }
            }
        }
        let mut out: Vec<Vec3> = (0..positions.len())
            .map(|i| {
                let n = match radial[i] {
                    Some(c) => positions[i] - c,
                    None => acc[i],
                };
                n.try_normalize().unwrap_or(Vec3::Z)
            })
            .collect();
        if symmetric {
            for i in 0..out.len() {
                let j = map[i] as usize;
                if j == i {
                    out[i].x = 0.0;
                    out[i] = out[i].try_normalize().unwrap_or(Vec3::Z);
                } else if positions[i].x < 0.0 {
                    out[i] = mirror(out[j]);
                }
            }
        }
        out
    }
}

impl Model {
    /// The name of the surface a vertex belongs to.
    fn surface_of(&self, v: u32) -> &str {
        self.surfaces
            .iter()
            .find(|s| s.triangles.iter().any(|t| t.contains(&v)))
            .map_or("unused vertex", |s| s.name.as_str())
    }
}

/// Whether two tags name the same kind of vertex (anchors compared loosely).
fn tags_match(a: &Tag, b: &Tag) -> bool {
    a.part == b.part
        && a.lip == b.lip
        && a.lid == b.lid
        && (a.anchor - b.anchor).abs().max_element() <= 1e-3
}
