# PNG through cairo: target_sources(puppet_formats PRIVATE ...). A build without cairo (a
# board's, cmake/PuppetLiveDependencies.cmake) gets the writer and reader that refuse.
if(TARGET PkgConfig::CAIRO)
  target_sources(puppet_formats PRIVATE src/image/png.cpp)
  target_link_libraries(puppet_formats PRIVATE PkgConfig::CAIRO)
else()
  target_sources(puppet_formats PRIVATE src/image/png_unavailable.cpp)
endif()
