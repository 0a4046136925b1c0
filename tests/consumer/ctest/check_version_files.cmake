# cmake -P script of the ctest entry version_is_consistent: CITATION.cff and
# CHANGELOG.md name the version of project() (OLC_VERSION).
file(STRINGS ${OLC_SOURCE_DIR}/CITATION.cff cff_version REGEX "^version:")
if(NOT cff_version MATCHES "^version: *\"?${OLC_VERSION}\"?$")
  message(FATAL_ERROR "CITATION.cff has '${cff_version}', the project is ${OLC_VERSION}")
endif()
file(STRINGS ${OLC_SOURCE_DIR}/CHANGELOG.md entry REGEX "^## \\[${OLC_VERSION}\\]")
if(NOT entry)
  message(FATAL_ERROR "CHANGELOG.md has no section '## [${OLC_VERSION}]'")
endif()
