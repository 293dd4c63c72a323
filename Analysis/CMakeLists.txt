# Coarse-graining and layer metrics arrive with the analysis issue.
