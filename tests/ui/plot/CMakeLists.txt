# Qt Test tests of ui/plot
