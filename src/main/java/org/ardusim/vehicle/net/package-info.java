/** The fleet's TCP side: one selector thread accepting and reading all vehicles' GCS links; bounded non-blocking writes. */
package org.ardusim.vehicle.net;
