# The Qt 6 Widgets GUI (DESIGN.md section 8). core/, hal/, db/ and services/ never include Qt.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Test LinguistTools)

# The plot component: QPainter plots that paint into any QPainter (screen and PDF).
add_subdirectory(plot)
# The PDF reports (session, progress): their own library, linked by the GUI and the CLI.
add_subdirectory(report)
# Pages, models, the main window and the translations.
add_subdirectory(app)
