# Sources of the project format: target_sources(puppet_formats PRIVATE ...)
