# exorehab_ui (ui/app): pages, models, main window, translations
