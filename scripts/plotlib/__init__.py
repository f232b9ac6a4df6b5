"""scripts/plot's pieces: reading run directories, drawing the charts, writing the page."""
