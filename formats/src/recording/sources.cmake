# Sources of the recording format: target_sources(puppet_formats PRIVATE ...)
