# target_sources(puppet-train PRIVATE ...)
