// replaced by the surfaces module
