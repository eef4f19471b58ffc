# exorehab_ui_plot (ui/plot): filled in by the plot component
