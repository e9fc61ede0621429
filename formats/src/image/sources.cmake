# PNG through cairo: target_sources(puppet_formats PRIVATE ...)
target_sources(puppet_formats PRIVATE src/image/png.cpp)
target_link_libraries(puppet_formats PRIVATE PkgConfig::CAIRO)
