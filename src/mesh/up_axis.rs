use super::TriangleMesh;
use crate::config::UpAxis;
use glam::DVec3;

/// Rotates (never mirrors) the mesh so that its `up` axis becomes +Y, the
/// grid's layer axis.
/// `Auto` must be resolved to an axis first; it leaves the mesh as it is.
pub fn to_y_up(mesh: &mut TriangleMesh, up: UpAxis) {
    let rotate = |p: DVec3| match up {
        UpAxis::Y | UpAxis::Auto => p,
        // A −90° turn about X: +Z → +Y, +Y → −Z.
        UpAxis::Z => DVec3::new(p.x, p.z, -p.y),
        // A +90° turn about Z: +X → +Y, +Y → −X.
        UpAxis::X => DVec3::new(-p.y, p.x, p.z),
    };
    for p in &mut mesh.positions {
        *p = rotate(*p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_keep_handedness() {
        for up in [UpAxis::X, UpAxis::Y, UpAxis::Z] {
            let mut mesh = TriangleMesh {
                positions: vec![DVec3::X, DVec3::Y, DVec3::Z],
                ..Default::default()
            };
            to_y_up(&mut mesh, up);
            let [x, y, z] = [mesh.positions[0], mesh.positions[1], mesh.positions[2]];
            assert_eq!(x.cross(y), z, "{up:?} must be a rotation");
        }
        let mut mesh = TriangleMesh {
            positions: vec![DVec3::Z],
            ..Default::default()
        };
        to_y_up(&mut mesh, UpAxis::Z);
        assert_eq!(mesh.positions[0], DVec3::Y);
    }
}
