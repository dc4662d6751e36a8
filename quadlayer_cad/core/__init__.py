"""The geometry core: numpy, scipy and triangle only; never imports a CAD package."""
