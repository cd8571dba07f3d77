# comparison: metrics, heatmaps (filled by the comparison work)
