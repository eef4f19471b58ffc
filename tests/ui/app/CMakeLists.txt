# Qt Test tests of ui/app
