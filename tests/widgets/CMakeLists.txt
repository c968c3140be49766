# Viewport and layer tests under a real X server (GUI: QT_QPA_PLATFORM=xcb, Xvfb + Mesa).
waterline_test(test_viewport SOURCES test_viewport.cpp viewport_test_support.hpp
  LIBS waterline::widgets LABELS widgets GUI TIMEOUT 600)
# The same pixel checks at device pixel ratio 2 (high-DPI): positions and sizes are in
# device pixels, so the known cloud must land on the doubled pixel coordinates.
add_test(NAME test_viewport_hidpi COMMAND test_viewport
  rendersKnownCloudWherePointsMustBe resizeFollowsTheWidgetInDevicePixels pickKeyEmitsTheWorldPoint
  pickShownPointAndWorldToWidget)
set_tests_properties(test_viewport_hidpi PROPERTIES TIMEOUT 120 LABELS "widgets;gui"
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_SCALE_FACTOR=2;WATERLINE_DATA_DIR=${WATERLINE_DATA_DIR};WATERLINE_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
# The Measure tool's geometry (polyline length, nearest shown point to a click), no window.
waterline_test(test_measure_geometry SOURCES test_measure_geometry.cpp
  LIBS waterline::widgets LABELS widgets TIMEOUT 120)
