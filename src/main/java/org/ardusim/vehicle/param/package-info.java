/** The parameter registry (every parameter once: default, range, unit, doc) and its generated documentation. */
package org.ardusim.vehicle.param;
