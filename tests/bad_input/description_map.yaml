description: {text: free}
