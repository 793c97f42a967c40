# Visualisation

mesh_files:
  base:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/base/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/base.obj

  shoulder:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/shoulder/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/shoulder.obj

  upper_arm:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/upperarm/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/upperarm.obj
      mesh_files:

  forearm:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/forearm/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/forearm.obj

  wrist_1:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/wrist1/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/wrist1.obj
    visual_offset: -0.0775

  wrist_2:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/wrist2/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/wrist2.obj
    visual_offset: -0.0749

  wrist_3:
    visual:
      mesh:
        package: ur_description
        path: meshes/ur20/visual/wrist3/model.gltf
      material:
        name: "LightGrey"
        color: "0.7 0.7 0.7 1.0"
    collision:
      mesh:
        package: ur_description
        path: meshes/ur20/collision/wrist3.obj
    visual_offset: -0.07
