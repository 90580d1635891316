//! The software rasterizer: which brick, and which of its surfaces, each
//! pixel of a picture shows.
//!
//! Bricks are cut into their voxels and each voxel's outer faces (top, +x,
//! +z after the view's turn) and studs are rasterized by tiny-skia and kept
//! where they come later in painter's order than what a pixel shows. Voxels
//! of one grid are translates of one box, and a ray towards the reader
//! passes through voxels whose coordinates only grow, so the order of
//! x + y + z is a correct painter's order.

use super::projection::Projection;
use crate::brick::Layout;
use glam::{IVec3, UVec3, Vec2, Vec3};
use tiny_skia::{FillRule, Mask, Path, PathBuilder, Rect, Transform};

/// The part of a brick a pixel shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Surface {
    Top,
    /// The side facing +x after the turn (lower right).
    Right,
    /// The side facing +z after the turn (lower left).
    Left,
    StudSide,
    StudTop,
}

const SURFACES: [Surface; 5] = [
    Surface::Top,
    Surface::Right,
    Surface::Left,
    Surface::StudSide,
    Surface::StudTop,
];

/// Ids fit the 24 bits of a pixel's colour, 8 surfaces a brick, 0 for none.
pub(crate) const MAX_BRICKS: usize = (1 << 21) - 1;

/// A stud's radius and height, in studs (4.8 mm across and 1.7 mm high on
/// an 8 mm pitch).
const STUD_RADIUS: f32 = 0.3;
const STUD_HEIGHT: f32 = 1.7 / 8.0;

/// What each pixel shows: a brick of the layout and its surface.
pub(crate) struct IdImage {
    pub width: u32,
    pub height: u32,
    ids: Vec<u32>,
}

impl IdImage {
    pub fn at(&self, x: u32, y: u32) -> Option<(usize, Surface)> {
        decode(self.ids[(y * self.width + x) as usize])
    }

    /// The raw id of every pixel, row by row (0 where nothing is drawn).
    pub fn raw(&self) -> &[u32] {
        &self.ids
    }
}

pub(crate) fn decode(id: u32) -> Option<(usize, Surface)> {
    let v = id.checked_sub(1)?;
    Some(((v >> 3) as usize, SURFACES[(v & 7) as usize]))
}

fn encode(brick: usize, surface: Surface) -> u32 {
    let s = SURFACES
        .iter()
        .position(|&x| x == surface)
        .expect("surface");
    ((brick as u32) << 3 | s as u32) + 1
}

/// One thing to fill, in painter's order (`key`, as `IdCanvas::order`).
struct Drawable {
    key: i32,
    brick: usize,
    cell: IVec3,
    what: Shape,
}

#[derive(Clone, Copy)]
enum Shape {
    Top,
    Right,
    Left,
    Stud,
}

/// Rasterizes `drawn` (indices into the layout's bricks) as seen through
/// `projection` into a `width` × `height` id image.
pub(crate) fn draw_ids(
    layout: &Layout,
    drawn: &[usize],
    projection: &Projection,
    width: u32,
    height: u32,
) -> IdImage {
    let mut canvas = IdCanvas::new(layout, *projection, width, height);
    canvas.add(layout, drawn);
    canvas.image()
}

/// An id image bricks are added to a step at a time: each pixel keeps the
/// surface drawn last in painter's order, so a brick added later behind
/// others stays hidden, and a brick's faces hidden by one added later are
/// drawn over by it (a ray towards the reader leaves a voxel through a face
/// it shares with the next one, whose own faces then lie in front). A
/// booklet's steps so draw each brick once, not once a step.
pub(crate) struct IdCanvas {
    projection: Projection,
    /// The grid after the view's turn.
    dims: UVec3,
    occupied: Vec<bool>,
    width: u32,
    height: u32,
    ids: Vec<u32>,
    /// Each pixel's place in painter's order: twice the voxel's
    /// x + y + z for a face, one more for a stud on it (a stud lies in the
    /// voxel above, in front of faces at the same sum, behind the next).
    order: Vec<i32>,
}

impl IdCanvas {
    pub(crate) fn new(layout: &Layout, projection: Projection, width: u32, height: u32) -> Self {
        let dims = Projection::turned_dims(projection.view, layout.dims);
        let (width, height) = (width.max(1), height.max(1));
        IdCanvas {
            projection,
            dims,
            occupied: vec![false; (dims.x * dims.y * dims.z) as usize],
            width,
            height,
            ids: vec![0; (width * height) as usize],
            order: vec![i32::MIN; (width * height) as usize],
        }
    }

    fn cell_index(&self, c: IVec3) -> Option<usize> {
        let d = self.dims;
        (c.cmpge(IVec3::ZERO).all() && c.cmplt(d.as_ivec3()).all())
            .then(|| ((c.y as u32 * d.z + c.z as u32) * d.x + c.x as u32) as usize)
    }

    fn free(&self, c: IVec3) -> bool {
        self.cell_index(c).is_none_or(|k| !self.occupied[k])
    }

    /// Draws `bricks` (not drawn before) over what is drawn.
    pub(crate) fn add(&mut self, layout: &Layout, bricks: &[usize]) {
        let turned: Vec<(usize, IVec3, UVec3)> = bricks
            .iter()
            .map(|&i| {
                let b = &layout.bricks[i];
                let (lo, size) = self.projection.turn_box(b.pos, b.dims);
                (i, lo, size)
            })
            .collect();
        for &(_, lo, size) in &turned {
            for c in cells(lo, size) {
                if let Some(k) = self.cell_index(c) {
                    self.occupied[k] = true;
                }
            }
        }
        let mut list: Vec<Drawable> = Vec::new();
        for &(i, lo, size) in &turned {
            let hi = lo + size.as_ivec3() - IVec3::ONE;
            for c in cells(lo, size) {
                let key = 2 * (c.x + c.y + c.z);
                let mut add = |what: Shape, key: i32| {
                    list.push(Drawable {
                        key,
                        brick: i,
                        cell: c,
                        what,
                    })
                };
                if c.y == hi.y && self.free(c + IVec3::Y) {
                    add(Shape::Top, key);
                    add(Shape::Stud, key + 1);
                }
                if c.x == hi.x && self.free(c + IVec3::X) {
                    add(Shape::Right, key);
                }
                if c.z == hi.z && self.free(c + IVec3::Z) {
                    add(Shape::Left, key);
                }
            }
        }
        list.sort_by_key(|d| d.key);
        for d in &list {
            let c = d.cell.as_vec3();
            let face = |corners: [Vec3; 4], surface: Surface| {
                let q = corners.map(|p| self.projection.screen(c + p));
                (quad_path(q), surface)
            };
            let paths = match d.what {
                Shape::Top => vec![face(
                    [
                        Vec3::Y,
                        Vec3::new(1.0, 1.0, 0.0),
                        Vec3::ONE,
                        Vec3::new(0.0, 1.0, 1.0),
                    ],
                    Surface::Top,
                )],
                Shape::Right => vec![face(
                    [
                        Vec3::X,
                        Vec3::new(1.0, 1.0, 0.0),
                        Vec3::ONE,
                        Vec3::new(1.0, 0.0, 1.0),
                    ],
                    Surface::Right,
                )],
                Shape::Left => vec![face(
                    [
                        Vec3::Z,
                        Vec3::new(1.0, 0.0, 1.0),
                        Vec3::ONE,
                        Vec3::new(0.0, 1.0, 1.0),
                    ],
                    Surface::Left,
                )],
                Shape::Stud => stud_paths(c, &self.projection),
            };
            for (path, surface) in paths {
                self.fill(&path, encode(d.brick, surface), d.key);
            }
        }
    }

    /// Fills `path` with `id` where nothing later in painter's order than
    /// `order` is drawn.
    fn fill(&mut self, path: &Path, id: u32, order: i32) {
        let bounds = path.bounds();
        let x0 = (bounds.left().floor() as i32 - 1).max(0);
        let y0 = (bounds.top().floor() as i32 - 1).max(0);
        let x1 = (bounds.right().ceil() as i32 + 1).min(self.width as i32);
        let y1 = (bounds.bottom().ceil() as i32 + 1).min(self.height as i32);
        if x1 <= x0 || y1 <= y0 {
            return;
        }
        let (w, h) = ((x1 - x0) as u32, (y1 - y0) as u32);
        let Some(mut mask) = Mask::new(w, h) else {
            return;
        };
        mask.fill_path(
            path,
            FillRule::Winding,
            false,
            Transform::from_translate(-x0 as f32, -y0 as f32),
        );
        for (k, &m) in mask.data().iter().enumerate() {
            if m == 0 {
                continue;
            }
            let (x, y) = (x0 as u32 + k as u32 % w, y0 as u32 + k as u32 / w);
            let p = (y * self.width + x) as usize;
            if order >= self.order[p] {
                self.order[p] = order;
                self.ids[p] = id;
            }
        }
    }

    /// The id of every pixel drawn so far, row by row.
    pub(crate) fn raw(&self) -> &[u32] {
        &self.ids
    }

    /// What is drawn so far.
    pub(crate) fn image(&self) -> IdImage {
        IdImage {
            width: self.width,
            height: self.height,
            ids: self.ids.clone(),
        }
    }
}

fn cells(lo: IVec3, size: UVec3) -> impl Iterator<Item = IVec3> {
    let s = size.as_ivec3();
    (0..s.y).flat_map(move |y| {
        (0..s.z).flat_map(move |z| (0..s.x).map(move |x| lo + IVec3::new(x, y, z)))
    })
}

fn quad_path(corners: [Vec2; 4]) -> Path {
    let mut pb = PathBuilder::new();
    pb.move_to(corners[0].x, corners[0].y);
    for c in &corners[1..] {
        pb.line_to(c.x, c.y);
    }
    pb.close();
    pb.finish().unwrap_or_else(|| {
        PathBuilder::from_rect(Rect::from_xywh(-2.0, -2.0, 1.0, 1.0).expect("a rect"))
    })
}

/// A stud on voxel `c`, in drawing order: its side (the lower half of its
/// foot, and the band up to its top) and its top.
fn stud_paths(c: Vec3, projection: &Projection) -> Vec<(Path, Surface)> {
    // A horizontal circle of radius r is an ellipse √2·r·cos 30° wide and
    // √2·r·sin 30° high on screen.
    let r = STUD_RADIUS * projection.scale * std::f32::consts::SQRT_2;
    let (rx, ry) = (r * 0.866_025_4, r * 0.5);
    let foot = projection.screen(c + Vec3::new(0.5, 1.0, 0.5));
    let top = projection.screen(c + Vec3::new(0.5, 1.0 + STUD_HEIGHT / projection.layer, 0.5));
    [
        (
            Rect::from_ltrb(foot.x - rx, foot.y - ry, foot.x + rx, foot.y + ry)
                .and_then(PathBuilder::from_oval),
            Surface::StudSide,
        ),
        (
            Rect::from_ltrb(foot.x - rx, top.y, foot.x + rx, foot.y).map(PathBuilder::from_rect),
            Surface::StudSide,
        ),
        (
            Rect::from_ltrb(top.x - rx, top.y - ry, top.x + rx, top.y + ry)
                .and_then(PathBuilder::from_oval),
            Surface::StudTop,
        ),
    ]
    .into_iter()
    .filter_map(|(path, surface)| path.map(|p| (p, surface)))
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::Brick;

    #[test]
    fn an_id_names_its_brick_and_surface() {
        for (brick, surface) in [
            (0, Surface::Top),
            (12_345, Surface::Left),
            (MAX_BRICKS - 1, Surface::StudTop),
        ] {
            let id = encode(brick, surface);
            assert!(id < 1 << 24, "ids fit a pixel's 24 bits");
            assert_eq!(decode(id), Some((brick, surface)));
        }
        assert_eq!(decode(0), None);
    }

    /// A layout of random bricks stacked on the ones below.
    fn random_layout(seed: u64) -> Layout {
        use rand::{RngExt, SeedableRng, rngs::Xoshiro256PlusPlus};
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let dims = UVec3::new(10, 6, 10);
        let mut taken = std::collections::HashSet::new();
        let mut bricks = Vec::new();
        for y in 0..dims.y as i32 {
            for _ in 0..30 {
                let (sx, sz) = [(1, 1), (1, 2), (2, 1), (2, 4), (4, 2)][rng.random_range(0..5)];
                let (x, z) = (rng.random_range(0..=10 - sx), rng.random_range(0..=10 - sz));
                let own: Vec<(i32, i32, i32)> = (x..x + sx)
                    .flat_map(|x| (z..z + sz).map(move |z| (x, y, z)))
                    .collect();
                if own.iter().all(|c| !taken.contains(c)) {
                    taken.extend(own);
                    bricks.push(Brick::wildcard([x, y, z], [sx as u32, 1, sz as u32]));
                }
            }
        }
        Layout { dims, bricks }
    }

    #[test]
    fn bricks_added_step_by_step_draw_what_all_at_once_draws() {
        for seed in 0..6 {
            let layout = random_layout(seed);
            for view in 0..4 {
                let projection = Projection {
                    view,
                    dims: layout.dims,
                    layer: 1.2,
                    scale: 12.0,
                    origin: Vec2::new(150.0, 60.0),
                };
                let all: Vec<usize> = (0..layout.bricks.len()).collect();
                let whole = draw_ids(&layout, &all, &projection, 300, 260);
                // In steps of three, from the top down: every later brick
                // goes in under or behind earlier ones.
                let mut canvas = IdCanvas::new(&layout, projection, 300, 260);
                let backwards: Vec<usize> = all.iter().rev().copied().collect();
                for step in backwards.chunks(3) {
                    canvas.add(&layout, step);
                }
                let stepwise = canvas.image();
                let differ = whole
                    .raw()
                    .iter()
                    .zip(stepwise.raw())
                    .filter(|(a, b)| a != b)
                    .count();
                let drawn = whole.raw().iter().filter(|&&id| id != 0).count();
                assert!(drawn > 10_000, "the picture shows the model");
                // Only pixels whose centre lies on an edge two faces share
                // may go to either.
                assert!(
                    differ * 1000 < drawn,
                    "seed {seed}, view {view}: {differ} of {drawn} pixels differ"
                );
            }
        }
    }

    #[test]
    fn the_nearer_brick_wins_whatever_order_they_come_in() {
        // Brick 1 is one stud nearer along x and z: at the pixel on brick
        // 0's front edge, 0.6 studs below the origin, brick 1 is in front
        // (worked out in the projection's formula: the edge runs from
        // y = 0.02 to 1.0 studs below the origin, brick 1's top spans 0.02
        // to 1.02 there and the foot of its stud 0.31 to 0.73).
        let layout = Layout {
            dims: UVec3::new(2, 1, 2),
            bricks: vec![
                Brick::wildcard([0, 0, 0], [1, 1, 1]),
                Brick::wildcard([1, 0, 1], [1, 1, 1]),
            ],
        };
        let projection = Projection {
            view: 0,
            dims: layout.dims,
            layer: 1.2,
            scale: 20.0,
            origin: Vec2::new(30.0, 30.0),
        };
        let (x, y) = (30 + 1, 30 + 12);
        for drawn in [[0, 1], [1, 0]] {
            let ids = draw_ids(&layout, &drawn, &projection, 60, 80);
            assert_eq!(ids.at(x, y), Some((1, Surface::StudSide)));
            // Added one at a time, in either order.
            let mut canvas = IdCanvas::new(&layout, projection, 60, 80);
            canvas.add(&layout, &drawn[..1]);
            canvas.add(&layout, &drawn[1..]);
            assert_eq!(canvas.image().at(x, y), Some((1, Surface::StudSide)));
        }
        // Brick 0 alone shows its sides there.
        let ids = draw_ids(&layout, &[0], &projection, 60, 80);
        assert!(matches!(
            ids.at(x, y),
            Some((0, Surface::Right | Surface::Left))
        ));
        assert_eq!(ids.at(0, 0), None);
    }
}
