# The translations stay complete: a new or changed GUI string without a German translation,
# or a translation of a string the sources no longer have, fails translations_complete.
# The .ts files are compiled and embedded by app/gui (qt_add_translations).
if(WATERLINE_BUILD_TESTS AND TARGET waterline AND TARGET Qt6::lupdate)
  add_test(NAME translations_complete
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-translations.sh $<TARGET_FILE:Qt6::lupdate>
                   ${PROJECT_BINARY_DIR}/app/gui/.lupdate/waterline_project.cmake
                   ${Qt6LinguistTools_DIR}/GenerateLUpdateProject.cmake ${PROJECT_SOURCE_DIR})
  set_tests_properties(translations_complete PROPERTIES LABELS "gui;translations" TIMEOUT 120)
endif()
