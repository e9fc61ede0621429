# The container every puppet file shares (container_format.h): the header, the section
# table and the checksum, opened and written by one piece of code for the model and the
# tracker, each naming its own magic, versions, limits and sections (a ContainerFormat).
target_sources(puppet_runtime_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/crc32.cpp
  ${CMAKE_CURRENT_LIST_DIR}/problem.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sections.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_header.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/open_container.cpp
  ${CMAKE_CURRENT_LIST_DIR}/assemble_container.cpp
)
