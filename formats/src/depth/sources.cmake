# Sources of the depth format: target_sources(puppet_formats PRIVATE ...)
