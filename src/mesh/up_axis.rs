use super::TriangleMesh;
use crate::config::UpAxis;

/// Rotates (never mirrors) the mesh so that its `up` direction becomes +Y,
/// the grid's layer axis.
/// `Auto` must be resolved to a direction first; it leaves the mesh as it is.
pub fn to_y_up(mesh: &mut TriangleMesh, up: UpAxis) {
    for p in &mut mesh.positions {
        *p = up.turn(*p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn each_direction_turns_to_y_up_without_a_mirror() {
        let signed = [
            (UpAxis::X, DVec3::X),
            (UpAxis::Y, DVec3::Y),
            (UpAxis::Z, DVec3::Z),
            (UpAxis::NegX, -DVec3::X),
            (UpAxis::NegY, -DVec3::Y),
            (UpAxis::NegZ, -DVec3::Z),
        ];
        for (up, axis) in signed {
            let mut mesh = TriangleMesh {
                positions: vec![DVec3::X, DVec3::Y, DVec3::Z, axis],
                ..Default::default()
            };
            to_y_up(&mut mesh, up);
            let [x, y, z, turned] = [0, 1, 2, 3].map(|i| mesh.positions[i]);
            assert_eq!(x.cross(y), z, "{up:?} must be a rotation");
            assert_eq!(turned, DVec3::Y, "{up:?} must point up");
            for p in [DVec3::new(1.0, 2.0, 3.0), axis] {
                assert_eq!(up.unturn(up.turn(p)), p, "{up:?} unturns");
            }
        }
    }
}
