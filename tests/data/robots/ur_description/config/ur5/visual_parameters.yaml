mesh_files:
  base:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/base/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/base.obj

  shoulder:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/shoulder/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/shoulder.obj

  upper_arm:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/upperarm/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/upperarm.obj
      mesh_files:

  forearm:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/forearm/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/forearm.obj

  wrist_1:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/wrist1/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/wrist1.obj
    visual_offset: -0.093

  wrist_2:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/wrist2/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/wrist2.obj
    visual_offset: -0.095

  wrist_3:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur5/visual/wrist3/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur5/collision/wrist3.obj
    visual_offset: -0.0818
