# Sources of the datasets format: target_sources(puppet_formats PRIVATE ...)
