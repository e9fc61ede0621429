# The sample project and the programs that make it (models/sample/).
include(sample/sources.cmake OPTIONAL)
