# target_sources(puppet-run PRIVATE ...)
