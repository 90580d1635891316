//! The software rasterizer: which brick, and which of its surfaces, each
//! pixel of a picture shows.
//!
//! Bricks are cut into their voxels and each voxel's outer faces (top, +x,
//! +z after the view's turn) and studs are filled back to front by tiny-skia
//! into a pixmap whose colour is the surface's id. Voxels of one grid are
//! translates of one box, and a ray towards the reader passes through
//! voxels whose coordinates only grow, so drawing in order of x + y + z is a
//! correct painter's order.

use super::projection::Projection;
use crate::brick::Layout;
use glam::{IVec3, UVec3, Vec2, Vec3};
use tiny_skia::{BlendMode, FillRule, Paint, PathBuilder, Pixmap, Rect, Transform};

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

/// A stud's radius, in studs (4.8 mm across on an 8 mm pitch), and its
/// height in layers (1.7 mm of 9.6 mm).
const STUD_RADIUS: f32 = 0.3;
const STUD_HEIGHT: f32 = 1.7 / 9.6;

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

/// One thing to fill, in painter's order.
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
    let dims = Projection::turned_dims(projection.view, layout.dims);
    let turned: Vec<(usize, IVec3, UVec3)> = drawn
        .iter()
        .map(|&i| {
            let b = &layout.bricks[i];
            let (lo, size) = projection.turn_box(b.pos, b.dims);
            (i, lo, size)
        })
        .collect();
    let mut occupied = vec![false; (dims.x * dims.y * dims.z) as usize];
    let cell_index = |c: IVec3| -> Option<usize> {
        (c.cmpge(IVec3::ZERO).all() && c.cmplt(dims.as_ivec3()).all())
            .then(|| ((c.y as u32 * dims.z + c.z as u32) * dims.x + c.x as u32) as usize)
    };
    for &(_, lo, size) in &turned {
        for c in cells(lo, size) {
            if let Some(k) = cell_index(c) {
                occupied[k] = true;
            }
        }
    }
    let free = |c: IVec3| cell_index(c).is_none_or(|k| !occupied[k]);
    let mut list: Vec<Drawable> = Vec::new();
    for &(i, lo, size) in &turned {
        let hi = lo + size.as_ivec3() - IVec3::ONE;
        for c in cells(lo, size) {
            let key = c.x + c.y + c.z;
            let mut add = |what: Shape, key: i32| {
                list.push(Drawable {
                    key,
                    brick: i,
                    cell: c,
                    what,
                })
            };
            if c.y == hi.y && free(c + IVec3::Y) {
                add(Shape::Top, key);
                // A stud stands in the voxel above: it is drawn with that
                // voxel's order.
                add(Shape::Stud, key + 1);
            }
            if c.x == hi.x && free(c + IVec3::X) {
                add(Shape::Right, key);
            }
            if c.z == hi.z && free(c + IVec3::Z) {
                add(Shape::Left, key);
            }
        }
    }
    list.sort_by_key(|d| (d.key, matches!(d.what, Shape::Stud)));

    let mut pixmap = Pixmap::new(width.max(1), height.max(1)).expect("picture size");
    let mut paint = Paint {
        anti_alias: false,
        blend_mode: BlendMode::Source,
        ..Paint::default()
    };
    let project = |p: Vec3| projection.screen(p);
    for d in &list {
        let c = d.cell.as_vec3();
        match d.what {
            Shape::Top => fill_quad(
                &mut pixmap,
                &mut paint,
                encode(d.brick, Surface::Top),
                [
                    c + Vec3::Y,
                    c + Vec3::new(1.0, 1.0, 0.0),
                    c + Vec3::ONE,
                    c + Vec3::new(0.0, 1.0, 1.0),
                ]
                .map(project),
            ),
            Shape::Right => fill_quad(
                &mut pixmap,
                &mut paint,
                encode(d.brick, Surface::Right),
                [
                    c + Vec3::X,
                    c + Vec3::new(1.0, 1.0, 0.0),
                    c + Vec3::ONE,
                    c + Vec3::new(1.0, 0.0, 1.0),
                ]
                .map(project),
            ),
            Shape::Left => fill_quad(
                &mut pixmap,
                &mut paint,
                encode(d.brick, Surface::Left),
                [
                    c + Vec3::Z,
                    c + Vec3::new(1.0, 0.0, 1.0),
                    c + Vec3::ONE,
                    c + Vec3::new(0.0, 1.0, 1.0),
                ]
                .map(project),
            ),
            Shape::Stud => fill_stud(&mut pixmap, &mut paint, d.brick, c, projection),
        }
    }
    let ids = pixmap
        .pixels()
        .iter()
        .map(|p| u32::from(p.red()) << 16 | u32::from(p.green()) << 8 | u32::from(p.blue()))
        .collect();
    IdImage {
        width: pixmap.width(),
        height: pixmap.height(),
        ids,
    }
}

fn cells(lo: IVec3, size: UVec3) -> impl Iterator<Item = IVec3> {
    let s = size.as_ivec3();
    (0..s.y).flat_map(move |y| {
        (0..s.z).flat_map(move |z| (0..s.x).map(move |x| lo + IVec3::new(x, y, z)))
    })
}

fn set_id(paint: &mut Paint, id: u32) {
    paint.set_color_rgba8((id >> 16) as u8, (id >> 8) as u8, id as u8, 255);
}

fn fill_quad(pixmap: &mut Pixmap, paint: &mut Paint, id: u32, corners: [Vec2; 4]) {
    let mut pb = PathBuilder::new();
    pb.move_to(corners[0].x, corners[0].y);
    for c in &corners[1..] {
        pb.line_to(c.x, c.y);
    }
    pb.close();
    if let Some(path) = pb.finish() {
        set_id(paint, id);
        pixmap.fill_path(&path, paint, FillRule::Winding, Transform::identity(), None);
    }
}

/// A stud on voxel `c`: its side (the lower half of its foot, and the band
/// up to its top) and its top.
fn fill_stud(
    pixmap: &mut Pixmap,
    paint: &mut Paint,
    brick: usize,
    c: Vec3,
    projection: &Projection,
) {
    // A horizontal circle of radius r is an ellipse √2·r·cos 30° wide and
    // √2·r·sin 30° high on screen.
    let r = STUD_RADIUS * projection.scale * std::f32::consts::SQRT_2;
    let (rx, ry) = (r * 0.866_025_4, r * 0.5);
    let foot = projection.screen(c + Vec3::new(0.5, 1.0, 0.5));
    let top = projection.screen(c + Vec3::new(0.5, 1.0 + STUD_HEIGHT, 0.5));
    let side = encode(brick, Surface::StudSide);
    if let Some(oval) = Rect::from_ltrb(foot.x - rx, foot.y - ry, foot.x + rx, foot.y + ry)
        .and_then(PathBuilder::from_oval)
    {
        set_id(paint, side);
        pixmap.fill_path(&oval, paint, FillRule::Winding, Transform::identity(), None);
    }
    if let Some(band) = Rect::from_ltrb(foot.x - rx, top.y, foot.x + rx, foot.y) {
        set_id(paint, side);
        pixmap.fill_rect(band, paint, Transform::identity(), None);
    }
    if let Some(oval) = Rect::from_ltrb(top.x - rx, top.y - ry, top.x + rx, top.y + ry)
        .and_then(PathBuilder::from_oval)
    {
        set_id(paint, encode(brick, Surface::StudTop));
        pixmap.fill_path(&oval, paint, FillRule::Winding, Transform::identity(), None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brick::Brick;

    #[test]
    fn an_id_comes_back_from_the_pixmap_unchanged() {
        let mut pixmap = Pixmap::new(4, 4).unwrap();
        let mut paint = Paint {
            anti_alias: false,
            blend_mode: BlendMode::Source,
            ..Paint::default()
        };
        for (brick, surface) in [
            (0, Surface::Top),
            (12_345, Surface::Left),
            (MAX_BRICKS - 1, Surface::StudTop),
        ] {
            let id = encode(brick, surface);
            set_id(&mut paint, id);
            pixmap.fill_rect(
                Rect::from_xywh(0.0, 0.0, 4.0, 4.0).unwrap(),
                &paint,
                Transform::identity(),
                None,
            );
            let p = pixmap.pixels()[5];
            let back = u32::from(p.red()) << 16 | u32::from(p.green()) << 8 | u32::from(p.blue());
            assert_eq!(decode(back), Some((brick, surface)));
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
            scale: 20.0,
            origin: Vec2::new(30.0, 30.0),
        };
        let (x, y) = (30 + 1, 30 + 12);
        for drawn in [[0, 1], [1, 0]] {
            let ids = draw_ids(&layout, &drawn, &projection, 60, 80);
            assert_eq!(ids.at(x, y), Some((1, Surface::StudSide)));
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
