# Sources of the bvh format: target_sources(puppet_formats PRIVATE ...)
