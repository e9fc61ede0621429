# Sources of the gltf format: target_sources(puppet_formats PRIVATE ...)
