# reports/errata.md is assembled from reports/errata/*.md; it must be current.
add_test(NAME errata_is_current
         COMMAND sh -c "${PROJECT_SOURCE_DIR}/reports/make_errata.sh | diff -u ${PROJECT_SOURCE_DIR}/reports/errata.md -")
set_tests_properties(errata_is_current PROPERTIES LABELS "reports")
