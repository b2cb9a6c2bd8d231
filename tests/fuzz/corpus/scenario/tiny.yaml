name: tiny
objects: [{name: b, size: [0.05, 0.05, 0.1], mass: 0.3, pose: {xyz: [0.6, 0, 0.8]}, markers: [{id: 1, size: 0.03, face: +z}]}]
task: {object: b, poses: [{translate: [0, 0, 0.05], rotate_deg: {axis: [0, 1, 0], angle: 45}, duration: 2}], wrenches: [gravity, {force: [1, 0, 0], frame: object}]}

