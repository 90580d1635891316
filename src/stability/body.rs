//! A brick as the force model sees it: a box on the stud grid with its mass,
//! in studs across and plates up, so bricks and plates stack alike.

use crate::brick::Layout;
use crate::config::BrickLibrary;
use crate::config::Physics;
use glam::{DVec3, IVec3};

/// Plates in the height of one brick.
pub const PLATES_PER_BRICK: i32 = 3;

/// What a force does to a body: force along x, y and z and torque about
/// the x and z axes through its centre. Torque about the vertical involves
/// only horizontal forces, which nothing but the contacts themselves exert,
/// so the force model keeps no row for it.
pub(crate) type Wrench = [f64; 5];

/// A rigid box: `min` is its lowest corner, `size` its extent (x and z in
/// studs, y in plates).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Its lowest corner (studs, plates).
    pub min: IVec3,
    /// Its extent (studs, plates).
    pub size: IVec3,
    /// Its mass.
    pub grams: f64,
}

impl Body {
    /// The corner opposite `min`.
    pub fn max(&self) -> IVec3 {
        self.min + self.size
    }

    /// One stud wide: the knobs below it grip at four points, not three.
    pub fn one_wide(&self) -> bool {
        self.size.x.min(self.size.z) < 2
    }

    /// Its centre of mass, in stud pitches (y scaled by `plate_height`).
    pub fn centre(&self, plate_height: f64) -> DVec3 {
        let c = self.min.as_dvec3() + self.size.as_dvec3() / 2.0;
        DVec3::new(c.x, c.y * plate_height, c.z)
    }

    /// The wrench of `force` acting at `at` (stud pitches, y scaled by
    /// `plate_height`).
    pub(crate) fn wrench(&self, plate_height: f64, at: DVec3, force: DVec3) -> Wrench {
        let r = at - self.centre(plate_height);
        [
            force.x,
            force.y,
            force.z,
            r.y * force.z - r.z * force.y,
            r.x * force.y - r.y * force.x,
        ]
    }

    /// The (x, z) studs of its footprint.
    pub fn footprint(&self) -> impl Iterator<Item = (i32, i32)> + '_ {
        (self.min.z..self.max().z)
            .flat_map(move |z| (self.min.x..self.max().x).map(move |x| (x, z)))
    }
}

/// The bodies of a layout, one per brick in its order: a layer is a brick
/// or a plate high (as the library's parts are), and a brick weighs what
/// its part weighs.
pub fn bodies_of(layout: &Layout, library: &BrickLibrary, physics: &Physics) -> Vec<Body> {
    let per_layer = library.plates_per_layer() as i32;
    layout
        .bricks
        .iter()
        .map(|b| {
            let d = b.dims.as_ivec3();
            let part = library
                .find(b.dims)
                .map(|t| library.get(t).part.as_str())
                .unwrap_or("");
            let plates = d.y * per_layer;
            Body {
                min: IVec3::new(b.pos.x, b.pos.y * per_layer, b.pos.z),
                size: IVec3::new(d.x, plates, d.z),
                grams: physics.grams(part, b.dims.x * b.dims.z, plates as u32),
            }
        })
        .collect()
}
