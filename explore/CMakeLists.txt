# dock-explore: design-space studies (issue 4)
