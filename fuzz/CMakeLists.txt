# fuzz targets (issue 5)
