"""The mechanics of the suspension loads: upright statics (J^T T = W), the free body, contact patches, weight transfer, roll stiffness, compliance and deformation."""
