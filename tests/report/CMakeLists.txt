# The PDF inspection report (docs/cli.md "report"): `waterline-cli report` on a short
# simulated mission, reconstructed and evaluated, its text read back with pdftotext
# (poppler-utils) and its pages with pdfinfo. Under Xvfb like the GUI tests (the model
# views render through GLX); one case runs the command without DISPLAY.
waterline_test(test_cli_report SOURCES test_cli_report.cpp LIBS wl_sim wl_io
  LABELS report cli GUI TIMEOUT 600)
add_dependencies(test_cli_report waterline-cli)
