# The waterline GUI driven with QTest under Xvfb (GUI label), and the --screenshot process.
waterline_test(test_main_window SOURCES test_main_window.cpp
  LIBS waterline_gui waterline_resources LABELS app GUI TIMEOUT 300)
add_dependencies(test_main_window waterline)
# The translation test reads the .qm that qt_add_translations builds for waterline.
add_dependencies(test_main_window waterline_lrelease)
